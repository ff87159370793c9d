// A PLY file's header (Turk's format, as Paul Bourke's description gives it): the format, and
// each element with its count and properties. ply_reader.cpp reads the data it describes.
#pragma once

#include <meso/core/result.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace meso {

enum class PlyType : uint8_t {
    kInt8,
    kUint8,
    kInt16,
    kUint16,
    kInt32,
    kUint32,
    kFloat32,
    kFloat64
};

// The type a header names ("uchar" or "uint8", ...), or nullopt.
std::optional<PlyType> plyType(std::string_view name);
// Bytes of one value of the type.
size_t plyTypeSize(PlyType t);

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::kFloat32;
    bool isList = false;
    PlyType countType = PlyType::kUint8;
};

struct PlyElement {
    std::string name;
    uint64_t count = 0;
    std::vector<PlyProperty> properties;
    bool fixedSize() const {
        for (const PlyProperty& p : properties)
            if (p.isList) return false;
        return true;
    }
    // Bytes of one binary instance at least (each list at least its count).
    size_t minimumBytes() const {
        size_t bytes = 0;
        for (const PlyProperty& p : properties)
            bytes += plyTypeSize(p.isList ? p.countType : p.type);
        return bytes;
    }
};

enum class PlyFormat { kAscii, kBinaryLittle, kBinaryBig };

struct PlyHeader {
    PlyFormat format = PlyFormat::kAscii;
    std::vector<PlyElement> elements;
    size_t dataOffset = 0;
};

// The header at the start of `bytes`. Errors (input, naming `path` and the header line): not a
// PLY file, an unknown format, type or keyword, a bad element or property line, no
// end_header.
Result<PlyHeader> parsePlyHeader(std::span<const char> bytes, const std::string& path);

} // namespace meso
