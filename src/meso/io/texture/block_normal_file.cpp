#include <meso/io/texture/block_normal_file.h>

#include <meso/core/atomic_file.h>
#include <meso/io/texture/block_texture.h>
#include <meso/io/image/image_io.h>

namespace meso {

namespace {

// The block format and metadata of a normal map written as blocks; bc4 is a usage error.
Result<ImageWriteOptions> blockNormalOptions(const std::string& path,
                                             std::optional<BlockFormat> format,
                                             GreenConvention green,
                                             std::map<std::string, std::string> extra,
                                             const BlockFileOptions& block) {
    const bool objectSpace = extra.count("space") && extra.at("space") == "object";
    const BlockFormat chosen = format.value_or(objectSpace ? BlockFormat::kBc7 : BlockFormat::kBc5);
    if (chosen == BlockFormat::kBc4) {
        return usageError(path,
                          "bc4 holds one channel; a normal map needs bc5 (tangent space) or bc7");
    }
    ImageWriteOptions options;
    options.blockFormat = chosen;
    options.bc7Quality = block.bc7Quality;
    options.metadata = std::move(extra);
    options.zstdLevel = block.zstdLevel;
    if (chosen == BlockFormat::kBc7 || (isAstc(chosen) && objectSpace)) {
        options.metadata["encoding"] = "rgb8";
    } else {
        options.metadata["map"] = objectSpace ? "object-normal" : "normal";
        if (isAstc(chosen) && block.astcRg) options.metadata["encoding"] = "rg";
    }
    if (green != GreenConvention::kUnknown) options.metadata["green"] = toString(green);
    return options;
}

} // namespace

Status writeBlockNormalCodes(const std::string& path, const Image& codes,
                             std::optional<BlockFormat> format, GreenConvention green,
                             std::map<std::string, std::string> extra,
                             const BlockFileOptions& block) {
    Result<ImageWriteOptions> options =
        blockNormalOptions(path, format, green, std::move(extra), block);
    if (!options) return options.error();
    return writeImage(path, codes, *options);
}

Status writeBlockNormalCodes(const std::string& path, const CodeImage8& codes,
                             std::optional<BlockFormat> format, GreenConvention green,
                             std::map<std::string, std::string> extra,
                             const BlockFileOptions& block) {
    Result<ImageWriteOptions> options =
        blockNormalOptions(path, format, green, std::move(extra), block);
    if (!options) return options.error();
    Result<BlockTexture> texture = encodeBlockTexture(codes, *options->blockFormat, false,
                                                      options->metadata, path, block.bc7Quality);
    if (!texture) return texture.error();
    texture->zstdLevel = block.zstdLevel;
    AtomicFile file(path);
    MESO_TRY(writeBlockTexture(file.temporaryPath().string(), path, *texture));
    return file.commit();
}

Status writeBlockNormalMap(const std::string& path, const Image& normals,
                           std::optional<BlockFormat> format, GreenConvention green,
                           std::map<std::string, std::string> extra,
                           const BlockFileOptions& block) {
    Image codes(normals.width(), normals.height(), 3);
    for (size_t i = 0; i < codes.values().size(); ++i)
        codes.values()[i] = normals.values()[i] * 0.5f + 0.5f;
    return writeBlockNormalCodes(path, codes, format, green, std::move(extra), block);
}

} // namespace meso
