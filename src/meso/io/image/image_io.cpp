#include <meso/io/image/image_io.h>

#include <meso/core/atomic_file.h>
#include <meso/core/check.h>
#include <meso/core/text.h>
#include <meso/io/texture/block_texture.h>
#include <meso/io/image/oiio_backend.h>
#include <meso/io/image/png_file.h>
#include <meso/io/isolation/memory_file.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace meso {

namespace {

// Walks a PNG's chunks: a file cut short is refused here with a clear message, before libpng
// (which would print its own complaint on stderr) ever sees it.
Status checkPngStructure(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    const uint64_t size = uint64_t(in.tellg());
    in.seekg(0);
    unsigned char signature[8] = {};
    in.read(reinterpret_cast<char*>(signature), 8);
    static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (!in || std::memcmp(signature, kSignature, 8) != 0) return {}; // not a PNG
    uint64_t offset = 8;
    while (offset + 12 <= size) {
        unsigned char header[8];
        in.seekg(std::streamoff(offset));
        in.read(reinterpret_cast<char*>(header), 8);
        const uint64_t length = uint64_t(header[0]) << 24 | uint64_t(header[1]) << 16 |
                                uint64_t(header[2]) << 8 | uint64_t(header[3]);
        const std::string type(reinterpret_cast<const char*>(header + 4), 4);
        if (offset + 12 + length > size)
            return inputError(path, "truncated PNG (chunk " + type + " runs past the end)");
        if (type == "IEND") return {};
        offset += 12 + length;
    }
    return inputError(path, "truncated PNG (no IEND chunk)");
}

// A DDS or KTX2 file as its decoded level 0.
Result<LoadedImage> readBlockTextureImage(const std::string& path) {
    Result<BlockTexture> texture = readBlockTexture(path);
    if (!texture) return texture.error();
    BlockTexture first;
    first.format = texture->format;
    first.srgb = texture->srgb;
    first.levels = {texture->levels[0]};
    first.metadata = texture->metadata; // ASTC's normal layout
    first.opaqueBc1 = texture->opaqueBc1;
    Result<std::vector<Image>> levels = decodeBlockTexture(first, path);
    if (!levels) return levels.error();
    LoadedImage loaded;
    loaded.image = std::move(levels->front());
    loaded.info.format = hasKtx2Signature(path) ? "ktx2" : "dds";
    // bc1–bc5 palettes fall between 8-bit codes: readers must not snap them to 8 bits; bc6h
    // holds half floats.
    loaded.info.bitsPerChannel = texture->format == BlockFormat::kBc7 ? 8 : 16;
    loaded.info.isFloat = isHdrFormat(texture->format);
    loaded.info.colorSpaceTag = texture->srgb ? "sRGB" : "";
    loaded.info.metadata = std::move(texture->metadata);
    // bc5's x, y became rgb codes with z rebuilt: the "rg" encoding is consumed here.
    loaded.info.metadata.erase("encoding");
    loaded.info.blockFormat = blockFormatInfo(texture->format).name;
    loaded.info.supercompression = texture->supercompression;
    loaded.info.mipLevels = int(texture->levels.size());
    return loaded;
}

} // namespace

bool isWritableImageExtension(const std::string& path) {
    static const char* kExtensions[] = {".png", ".tga", ".tif", ".tiff",
                                        ".exr", ".hdr", ".dds", ".ktx2"};
    const std::string ext = lowerExtension(path);
    return std::any_of(std::begin(kExtensions), std::end(kExtensions),
                       [&](const char* e) { return ext == e; });
}

namespace {

// `descriptor`: the memory file whose /proc/self/fd path `path` is (readImageBytes), or -1.
Result<LoadedImage> readImageAs(const std::string& path, ColorSpace space, bool codes8,
                                int descriptor = -1) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) return inputError(path, "file not found");
    if (std::filesystem::is_directory(path, error)) return inputError(path, "is a directory");
    Result<LoadedImage> loaded = [&]() -> Result<LoadedImage> {
        if (hasPngSignature(path)) {
            MESO_TRY(checkPngStructure(path));
            return readPngFile(path, codes8);
        }
        if (hasBlockTextureSignature(path)) return readBlockTextureImage(path);
        return readImageThroughOiio(path, descriptor);
    }();
    if (!loaded) return loaded;
    if (loaded->info.isFloat)
        for (float v : loaded->image.values())
            if (!std::isfinite(v)) return inputError(path, "image contains NaN or infinite values");
    if (space == ColorSpace::kSrgb && !loaded->info.isFloat)
        loaded->image = srgbDecoded(std::move(loaded->image));
    return loaded;
}

} // namespace

Result<LoadedImage> readImage(const std::string& path, ColorSpace space) {
    return readImageAs(path, space, false);
}

Result<LoadedImage> readImageCodes8(const std::string& path) {
    return readImageAs(path, ColorSpace::kLinear, true);
}

Result<LoadedImage> readImageBytes(std::span<const unsigned char> bytes, const std::string& name,
                                   ColorSpace space) {
    if (bytes.empty()) return inputError(name, "the image is empty");
    Result<MemoryFile> file =
        MemoryFile::holding({reinterpret_cast<const char*>(bytes.data()), bytes.size()}, name);
    if (!file) return file.error();
    Result<LoadedImage> loaded = readImageAs(file->path(), space, false, file->descriptor());
    if (!loaded) return file->named(loaded.error(), name);
    return loaded;
}

Status writeImage(const std::string& path, const Image& image, const ImageWriteOptions& options) {
    if (!isWritableImageExtension(path))
        return outputError(path, "unknown image extension (use .png, .tga, .tif, .exr, .hdr, .dds "
                                 "or .ktx2)");
    if (image.empty()) return outputError(path, "image is empty");
    const std::string ext = lowerExtension(path);
    if (ext == ".hdr" && image.channels() != 3)
        return outputError(path, "Radiance HDR holds exactly three channels");
    AtomicFile file(path);
    MESO_TRY(
        writeImageFile(file.temporaryPath().string(), path, {&image, 1}, options, false, 0, 1));
    return file.commit();
}

Status writeImageFile(const std::string& temporaryPath, const std::string& reportedPath,
                      std::span<const Image> levels, const ImageWriteOptions& options,
                      bool mipChain, int firstLevel, int levelCount) {
    const std::string ext = lowerExtension(reportedPath);
    const bool hdrBlocks = isBlockTextureExtension(reportedPath) && options.blockFormat &&
                           isHdrFormat(*options.blockFormat);
    const bool floatFile = ext == ".exr" || ext == ".hdr" ||
                           ((ext == ".tif" || ext == ".tiff") && options.bits == 32) || hdrBlocks;
    // Integer files hold the encoded values: apply the sRGB curve first for colour data.
    const bool encodeSrgb = options.space == ColorSpace::kSrgb && !floatFile;
    std::vector<Image> encoded;
    if (encodeSrgb)
        for (const Image& level : levels) encoded.push_back(srgbEncoded(level));
    const std::span<const Image> source = encodeSrgb ? std::span<const Image>(encoded) : levels;
    if (isBlockTextureExtension(reportedPath)) {
        const BlockFormat format =
            options.blockFormat.value_or(defaultBlockFormat(levels[0], options.metadata));
        Result<BlockTexture> texture = encodeBlockTexture(
            source, format, encodeSrgb, options.metadata, reportedPath, options.bc7Quality);
        if (!texture) return texture.error();
        texture->zstdLevel = options.zstdLevel;
        return writeBlockTexture(temporaryPath, reportedPath, *texture);
    }
    if (ext == ".png") {
        MESO_CHECK(source.size() == 1, "a PNG file holds one level");
        PngWriteOptions png;
        png.bits = options.bits == 8 ? 8 : 16;
        png.srgbTagged = options.space == ColorSpace::kSrgb;
        png.metadata = options.metadata;
        if (mipChain) {
            png.metadata["mip_level"] = std::to_string(firstLevel);
            png.metadata["mip_levels"] = std::to_string(levelCount);
        }
        return writePngFile(temporaryPath, reportedPath, source[0], png);
    }
    const Result<const OiioBackend*> backend = oiioBackend(reportedPath);
    if (!backend) return backend.error();
    const OiioWriteRequest request{ext, options, mipChain, firstLevel, levelCount};
    return (*backend)->writeImage(temporaryPath, reportedPath, source, request);
}

} // namespace meso
