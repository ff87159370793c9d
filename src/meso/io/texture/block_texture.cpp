#include <meso/io/texture/block_texture.h>

#include <meso/core/text.h>
#include <meso/io/image/image_io.h>
#include <meso/io/texture/dds_file.h>
#include <meso/io/texture/ktx2_file.h>
#include <meso/maps/astc.h>
#include <meso/maps/normal_map_detect.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace meso {

namespace {

bool isTangentNormalMetadata(const std::map<std::string, std::string>& metadata) {
    const auto map = metadata.find("map");
    if (map != metadata.end()) return map->second == "normal";
    const auto space = metadata.find("space");
    if (space != metadata.end() && space->second == "object") return false;
    const auto encoding = metadata.find("encoding");
    return encoding != metadata.end() && encoding->second != "float32";
}

bool statesKind(const std::map<std::string, std::string>& metadata) {
    return metadata.count("map") || metadata.count("encoding") || metadata.count("mip_method");
}

Result<std::vector<uint8_t>> readWholeFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) return inputError(path, "cannot open file");
    const std::streamoff size = in.tellg();
    if (size < 0) return inputError(path, "cannot read file");
    if (uint64_t(size) > kMaxImageBytes) return inputError(path, "file is larger than 4 GiB");
    std::vector<uint8_t> bytes(static_cast<size_t>(size));
    in.seekg(0);
    in.read(reinterpret_cast<char*>(bytes.data()), size);
    if (!in) return inputError(path, "cannot read file");
    return bytes;
}

} // namespace

int maxMipLevels(int width, int height) {
    int levels = 1;
    for (int side = std::max(width, height); side > 1; side >>= 1) ++levels;
    return levels;
}

bool isBlockTextureExtension(const std::string& path) {
    const std::string ext = lowerExtension(path);
    return ext == ".dds" || ext == ".ktx2";
}

BlockFormat defaultBlockFormat(const Image& image,
                               const std::map<std::string, std::string>& metadata) {
    const auto map = metadata.find("map");
    if (image.channels() == 1) return BlockFormat::kBc4;
    if (map != metadata.end() &&
        (map->second == "height" || map->second == "ao" || map->second == "misses"))
        return BlockFormat::kBc4;
    if (isTangentNormalMetadata(metadata)) return BlockFormat::kBc5;
    return BlockFormat::kBc7;
}

namespace {

template <class Level>
Result<BlockTexture> encodeLevels(std::span<const Level> levels, BlockFormat format, bool srgb,
                                  std::map<std::string, std::string> metadata,
                                  const std::string& path, Bc7Quality bc7Quality) {
    if (format == BlockFormat::kBc5) {
        const bool normal = statesKind(metadata)
                                ? isTangentNormalMetadata(metadata)
                                : levels[0].channels() >= 3 && guessNormalMap(levels[0]).kind ==
                                                                   NormalMapKind::kTangentSpace;
        if (!normal) {
            return usageError(path,
                              "bc5 holds tangent-space normal maps (x, y; z rebuilt) and this map "
                              "is not one: use --format bc7 for colour, bc4 for one channel");
        }
        metadata["encoding"] = "rg";
    }
    BlockContent content =
        format == BlockFormat::kBc5 ? BlockContent::kTangentNormal : BlockContent::kData;
    if (isAstc(format) && isTangentNormalMetadata(metadata)) {
        // Engines' layout (x in RGB, y in A) unless the caller asked for bc5's channels.
        const auto encoding = metadata.find("encoding");
        const bool rg = encoding != metadata.end() && encoding->second == "rg";
        content = rg ? BlockContent::kTangentNormalRg : BlockContent::kTangentNormal;
        metadata["encoding"] = rg ? "rg" : "xxxy";
    }
    BlockTexture texture;
    texture.format = format;
    texture.srgb =
        srgb && (hasSrgbVariant(format) || (isAstc(format) && content == BlockContent::kData));
    metadata["format"] = blockFormatInfo(format).name;
    texture.metadata = std::move(metadata);
    for (const Level& level : levels)
        texture.levels.push_back(isAstc(format)
                                     ? encodeAstcBlocks(level, format, content, texture.srgb)
                                     : encodeBlocks(level, format, content, bc7Quality));
    return texture;
}

} // namespace

Result<BlockTexture> encodeBlockTexture(std::span<const Image> levels, BlockFormat format,
                                        bool srgb, std::map<std::string, std::string> metadata,
                                        const std::string& path, Bc7Quality bc7Quality) {
    return encodeLevels(levels, format, srgb, std::move(metadata), path, bc7Quality);
}

Result<BlockTexture> encodeBlockTexture(const CodeImage8& level, BlockFormat format, bool srgb,
                                        std::map<std::string, std::string> metadata,
                                        const std::string& path, Bc7Quality bc7Quality) {
    return encodeLevels(std::span<const CodeImage8>(&level, 1), format, srgb, std::move(metadata),
                        path, bc7Quality);
}

BlockContent astcNormalLayout(const BlockTexture& texture) {
    if (!isAstc(texture.format)) return BlockContent::kData;
    const auto encoding = texture.metadata.find("encoding");
    if (encoding == texture.metadata.end()) return BlockContent::kData;
    return encoding->second == "xxxy" ? BlockContent::kTangentNormal
           : encoding->second == "rg" ? BlockContent::kTangentNormalRg
                                      : BlockContent::kData;
}

Result<std::vector<Image>> decodeBlockTexture(const BlockTexture& texture,
                                              const std::string& path) {
    std::vector<Image> images;
    const BlockContent astcLayout = astcNormalLayout(texture);
    for (size_t l = 0; l < texture.levels.size(); ++l) {
        Result<Image> decoded = isAstc(texture.format)
                                    ? decodeAstcBlocks(texture.levels[l], texture.srgb, path)
                                    : decodeBlocks(texture.levels[l], path);
        if (!decoded) {
            Error error = decoded.error();
            error.place =
                "mip level " + std::to_string(l) + (error.place.empty() ? "" : ", " + error.place);
            return error;
        }
        if (texture.opaqueBc1)
            for (size_t i = 3; i < decoded->values().size(); i += 4) decoded->values()[i] = 1.0f;
        if (astcLayout != BlockContent::kData)
            images.push_back(rgbCodesFromBc5(astcNormalXy(*decoded, astcLayout)));
        else
            images.push_back(texture.format == BlockFormat::kBc5 ? rgbCodesFromBc5(*decoded)
                                                                 : std::move(*decoded));
    }
    return images;
}

namespace {

std::vector<uint8_t> fileHead(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::vector<uint8_t> head(12);
    in.read(reinterpret_cast<char*>(head.data()), 12);
    head.resize(size_t(std::max<std::streamsize>(0, in.gcount())));
    return head;
}

} // namespace

bool hasBlockTextureSignature(const std::string& path) {
    const std::vector<uint8_t> head = fileHead(path);
    return hasDdsSignature(head) || hasKtx2Signature(head);
}

bool hasKtx2Signature(const std::string& path) { return hasKtx2Signature(fileHead(path)); }

Result<BlockTexture> readBlockTexture(const std::string& path) {
    Result<std::vector<uint8_t>> bytes = readWholeFile(path);
    if (!bytes) return bytes.error();
    if (hasDdsSignature(*bytes)) return parseDdsFile(*bytes, path);
    if (hasKtx2Signature(*bytes)) return parseKtx2File(*bytes, path);
    return inputError(path, lowerExtension(path) == ".dds"
                                ? "not a DDS file (no 'DDS ' signature)"
                                : "not a KTX2 file (no KTX 20 identifier)");
}

Status writeBlockTexture(const std::string& temporaryPath, const std::string& reportedPath,
                         const BlockTexture& texture) {
    const bool dds = lowerExtension(reportedPath) == ".dds";
    if (dds && isAstc(texture.format))
        return outputError(reportedPath, "DDS holds no ASTC blocks: write a .ktx2 file");
    if (dds && texture.zstdLevel > 0)
        return outputError(reportedPath, "zstd supercompression needs a .ktx2 file");
    const std::vector<uint8_t> bytes = dds ? ddsFileHeader(texture) : ktx2FileBytes(texture);
    std::ofstream out(temporaryPath, std::ios::binary | std::ios::trunc);
    if (!out) return outputError(reportedPath, "cannot create file");
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    if (dds) // the levels follow the header as they are
        for (const BlockImage& level : texture.levels)
            out.write(reinterpret_cast<const char*>(level.bytes.data()),
                      std::streamsize(level.bytes.size()));
    out.close();
    if (!out) return outputError(reportedPath, "cannot write file (disk full?)");
    return {};
}

} // namespace meso
