#include <meso/io/mesh/ply_header.h>

#include <meso/io/text_scan.h>

#include <algorithm>
#include <cmath>

namespace meso {

std::optional<PlyType> plyType(std::string_view name) {
    if (name == "char" || name == "int8") return PlyType::kInt8;
    if (name == "uchar" || name == "uint8") return PlyType::kUint8;
    if (name == "short" || name == "int16") return PlyType::kInt16;
    if (name == "ushort" || name == "uint16") return PlyType::kUint16;
    if (name == "int" || name == "int32") return PlyType::kInt32;
    if (name == "uint" || name == "uint32") return PlyType::kUint32;
    if (name == "float" || name == "float32") return PlyType::kFloat32;
    if (name == "double" || name == "float64") return PlyType::kFloat64;
    return std::nullopt;
}

size_t plyTypeSize(PlyType t) {
    switch (t) {
    case PlyType::kInt8:
    case PlyType::kUint8: return 1;
    case PlyType::kInt16:
    case PlyType::kUint16: return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32: return 4;
    case PlyType::kFloat64: return 8;
    }
    return 1;
}

Result<PlyHeader> parsePlyHeader(std::span<const char> bytes, const std::string& path) {
    // The header ends at the first "end_header" line; it is small, so it is read line by line.
    TextScanner scan(bytes);
    PlyHeader header;
    bool sawFormat = false;
    if (!scan.nextLine() || scan.word() != "ply") return inputError(path, "not a PLY file");
    while (scan.nextLine()) {
        const std::string place = "header line " + std::to_string(scan.line());
        const std::string_view keyword = scan.word();
        if (keyword == "format") {
            const std::string_view kind = scan.word();
            if (kind == "ascii")
                header.format = PlyFormat::kAscii;
            else if (kind == "binary_little_endian")
                header.format = PlyFormat::kBinaryLittle;
            else if (kind == "binary_big_endian")
                header.format = PlyFormat::kBinaryBig;
            else
                return inputError(path, "unknown PLY format '" + std::string(kind) + "'", place);
            sawFormat = true;
        } else if (keyword == "element") {
            PlyElement element;
            element.name = std::string(scan.word());
            double count = -1;
            if (element.name.empty() || !scan.number(count) || count < 0 ||
                count != std::floor(count) || count > 1e18)
                return inputError(path, "bad element line", place);
            element.count = uint64_t(count);
            header.elements.push_back(std::move(element));
        } else if (keyword == "property") {
            if (header.elements.empty())
                return inputError(path, "property before any element", place);
            PlyProperty property;
            std::string_view type = scan.word();
            if (type == "list") {
                property.isList = true;
                const auto countType = plyType(scan.word());
                const auto itemType = plyType(scan.word());
                if (!countType || !itemType || *countType == PlyType::kFloat32 ||
                    *countType == PlyType::kFloat64)
                    return inputError(path, "bad list property", place);
                property.countType = *countType;
                property.type = *itemType;
            } else {
                const auto t = plyType(type);
                if (!t)
                    return inputError(path, "unknown property type '" + std::string(type) + "'",
                                      place);
                property.type = *t;
            }
            property.name = std::string(scan.word());
            if (property.name.empty()) return inputError(path, "property without a name", place);
            header.elements.back().properties.push_back(std::move(property));
        } else if (keyword == "end_header") {
            if (!sawFormat) return inputError(path, "PLY header without a format line");
            // The data starts after this line's '\n'.
            const size_t offset = size_t(scan.nextLineStart() - bytes.data());
            header.dataOffset = std::min(offset, bytes.size());
            return header;
        } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
            return inputError(path, "unknown PLY header line '" + std::string(keyword) + "'",
                              place);
        }
    }
    return inputError(path, "PLY header has no end_header line");
}

} // namespace meso
