#include <meso/io/image/exr_header.h>

#include <meso/io/image/image_io.h>
#include <meso/io/little_endian.h>
#include <meso/io/mapped_file.h>

#include <map>
#include <vector>

namespace meso {

namespace {

// The layout is OpenEXR's file format: magic, a version word whose bits say tiled, long names,
// deep and multi-part, then headers of (name\0 type\0 int32 size, value) attributes, each
// header ended by a zero byte (and the list of a multi-part file by one more), then the parts'
// chunk offset tables, 8 bytes per chunk.
constexpr uint32_t kMagic = 20000630;
constexpr uint32_t kTiledFlag = 0x200;
constexpr uint32_t kMultiPartFlag = 0x1000;
constexpr size_t kMaxNameLength = 255; // with the long-names flag; 31 without

struct Part {
    bool hasWindow = false;
    int64_t width = 0, height = 0;
    int compression = 0;
    bool tiled = false;
    uint32_t tileWidth = 0, tileHeight = 0;
    int64_t chunkCount = -1; // multi-part files state it
};

// Scan lines per chunk of each compression (OpenEXR's enum order); unknown ones get the most.
int64_t linesPerChunk(int compression) {
    static const int64_t kLines[] = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};
    return compression >= 0 && compression < 10 ? kLines[compression] : 256;
}

int64_t ceilDiv(int64_t a, int64_t b) { return (a + b - 1) / b; }

int32_t getI32(std::span<const uint8_t> in, size_t offset) { return int32_t(getU32(in, offset)); }

class HeaderWalk {
public:
    HeaderWalk(std::span<const uint8_t> bytes, const std::string& path)
        : mBytes(bytes), mPath(path) {}

    Status run() {
        const uint32_t version = getU32(mBytes, 4);
        const bool multiPart = version & kMultiPartFlag;
        mAt = 8;
        std::vector<Part> parts;
        for (;;) {
            Part part;
            part.tiled = version & kTiledFlag;
            size_t attributes = 0;
            for (;;) {
                std::string name;
                MESO_TRY(readName(name));
                if (name.empty()) break;
                MESO_TRY(readAttribute(name, part));
                ++attributes;
            }
            if (attributes == 0) {
                if (multiPart && !parts.empty()) break; // the empty header that ends the list
                return problem("OpenEXR header has no attributes");
            }
            parts.push_back(part);
            if (!multiPart) break;
        }
        uint64_t chunks = 0;
        for (const Part& part : parts) {
            if (!part.hasWindow) continue; // OpenEXR refuses it before it allocates
            if (part.width < 1 || part.height < 1) return problem("OpenEXR data window is empty");
            if (part.width > kMaxImageSide || part.height > kMaxImageSide)
                return problem("OpenEXR data window is " + std::to_string(part.width) + "x" +
                               std::to_string(part.height) + ", larger than 32768 on a side");
            if (part.chunkCount >= 0)
                chunks += uint64_t(part.chunkCount);
            else if (part.tiled && part.tileWidth > 0 && part.tileHeight > 0)
                chunks += uint64_t(ceilDiv(part.width, part.tileWidth) *
                                   ceilDiv(part.height, part.tileHeight)); // level 0 alone
            else if (!part.tiled)
                chunks += uint64_t(ceilDiv(part.height, linesPerChunk(part.compression)));
        }
        if (chunks > (mBytes.size() - mAt) / 8)
            return problem("OpenEXR file holds " + std::to_string(chunks) +
                           " chunks by its header but has room for the offsets of " +
                           std::to_string((mBytes.size() - mAt) / 8));
        return {};
    }

private:
    Error problem(const std::string& why) const { return inputError(mPath, why); }

    // A zero-terminated name (empty at the zero byte that ends a header).
    Status readName(std::string& name) {
        for (;;) {
            if (mAt >= mBytes.size()) return problem("OpenEXR header is cut short");
            const char c = char(mBytes[mAt++]);
            if (c == 0) return {};
            if (name.size() == kMaxNameLength) return problem("OpenEXR header name is too long");
            name += c;
        }
    }

    Status readAttribute(const std::string& name, Part& part) {
        std::string type;
        MESO_TRY(readName(type));
        if (type.empty()) return problem("OpenEXR attribute '" + name + "' has no type");
        if (mBytes.size() - mAt < 4) return problem("OpenEXR header is cut short");
        const int32_t size = getI32(mBytes, mAt);
        mAt += 4;
        if (size < 0 || uint64_t(size) > mBytes.size() - mAt)
            return problem("OpenEXR attribute '" + name + "' runs past the end of the file");
        const size_t value = mAt;
        mAt += size_t(size);
        if (!holdsItsSize(type, value, size_t(size)))
            return problem("OpenEXR attribute '" + name + "' of type " + type +
                           " does not fill its " + std::to_string(size) + " bytes");
        if (name == "dataWindow" && type == "box2i" && size == 16) {
            part.hasWindow = true;
            part.width = int64_t(getI32(mBytes, value + 8)) - getI32(mBytes, value) + 1;
            part.height = int64_t(getI32(mBytes, value + 12)) - getI32(mBytes, value + 4) + 1;
        } else if (name == "compression" && type == "compression" && size == 1) {
            part.compression = mBytes[value];
        } else if (name == "tiles" && type == "tiledesc" && size == 9) {
            part.tiled = true;
            part.tileWidth = getU32(mBytes, value);
            part.tileHeight = getU32(mBytes, value + 4);
        } else if (name == "type" && type == "string") {
            const std::string kind(reinterpret_cast<const char*>(mBytes.data() + value),
                                   size_t(size));
            part.tiled = kind == "tiledimage" || kind == "deeptile";
        } else if (name == "chunkCount" && type == "int" && size == 4) {
            part.chunkCount = getI32(mBytes, value);
            if (part.chunkCount < 0) return problem("OpenEXR chunk count is negative");
        }
        return {};
    }

    // OpenEXR reads a value of a type it knows by that type's layout, not by the size the header
    // states: where the two disagree, its reading leaves the walk here behind (and takes the
    // bytes that follow for sizes). A file OpenEXR wrote always agrees.
    bool holdsItsSize(const std::string& type, size_t value, size_t size) const {
        static const std::map<std::string, size_t> kFixed = {
            {"box2i", 16},      {"box2f", 16},   {"chromaticities", 32},
            {"compression", 1}, {"double", 8},   {"envmap", 1},
            {"float", 4},       {"int", 4},      {"keycode", 28},
            {"lineOrder", 1},   {"m33f", 36},    {"m33d", 72},
            {"m44f", 64},       {"m44d", 128},   {"rational", 8},
            {"tiledesc", 9},    {"timecode", 8}, {"v2i", 8},
            {"v2f", 8},         {"v2d", 16},     {"v3i", 12},
            {"v3f", 12},        {"v3d", 24},     {"deepImageState", 1}};
        if (const auto fixed = kFixed.find(type); fixed != kFixed.end())
            return size == fixed->second;
        const size_t end = value + size;
        if (type == "chlist") { // (name\0, 16 bytes) per channel, then a zero byte
            size_t at = value;
            while (at < end && mBytes[at] != 0) {
                while (at < end && mBytes[at] != 0) ++at;
                at += 1 + 16;
            }
            return at + 1 == end;
        }
        if (type == "preview") // width, height, then 4 bytes a pixel
            return size >= 8 &&
                   uint64_t(getU32(mBytes, value)) * getU32(mBytes, value + 4) * 4 == size - 8;
        if (type == "stringvector") { // (int32 length, characters) until the size is used up
            size_t at = value;
            while (at < end) {
                if (end - at < 4) return false;
                const int32_t length = getI32(mBytes, at);
                at += 4;
                if (length < 0 || size_t(length) > end - at) return false;
                at += size_t(length);
            }
            return true;
        }
        if (type == "floatvector") return size % 4 == 0;
        return true; // strings and types OpenEXR does not know take exactly their size
    }

    std::span<const uint8_t> mBytes;
    const std::string& mPath;
    size_t mAt = 0;
};

} // namespace

bool hasExrSignature(std::span<const uint8_t> bytes) {
    return bytes.size() >= 4 && getU32(bytes, 0) == kMagic;
}

Status checkExrHeader(std::span<const uint8_t> bytes, const std::string& path) {
    if (!hasExrSignature(bytes)) return {};
    if (bytes.size() < 8) return inputError(path, "OpenEXR header is cut short");
    return HeaderWalk(bytes, path).run();
}

Status checkExrHeaderFile(const std::string& path) {
    Result<MappedFile> file = MappedFile::open(path);
    if (!file) return {};
    const std::span<const char> bytes = file->bytes();
    return checkExrHeader({reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()}, path);
}

} // namespace meso
