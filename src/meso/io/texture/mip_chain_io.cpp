#include <meso/io/texture/mip_chain_io.h>

#include <meso/core/text.h>

#include <meso/core/atomic_file.h>

#include <meso/io/texture/block_texture.h>
#include <meso/io/image/oiio_backend.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>

namespace meso {

namespace {

bool extensionHoldsLevels(const std::string& ext) {
    return ext == ".exr" || ext == ".tif" || ext == ".tiff" || ext == ".dds" || ext == ".ktx2";
}

} // namespace

bool holdsMipLevels(const std::string& path) { return extensionHoldsLevels(lowerExtension(path)); }

std::string withStemSuffix(const std::string& path, const std::string& suffix) {
    const std::filesystem::path p(path);
    return (p.parent_path() / (p.stem().string() + suffix + p.extension().string())).string();
}

std::vector<std::string> mipChainFiles(const std::string& path, int levelCount) {
    if (holdsMipLevels(path) || levelCount <= 1) return {path};
    std::vector<std::string> files;
    for (int l = 0; l < levelCount; ++l)
        files.push_back(withStemSuffix(path, "_mip" + std::to_string(l)));
    return files;
}

Status writeMipChains(std::span<const MipChainOutput> chains) {
    AtomicFileSet files;
    for (const MipChainOutput& chain : chains) {
        if (!isWritableImageExtension(chain.path))
            return outputError(chain.path,
                               "unknown image extension (use .png, .tga, .tif, .exr, .hdr, .dds "
                               "or .ktx2)");
        if (chain.levels.empty() || chain.levels[0].empty())
            return outputError(chain.path, "mip chain is empty");
        const Image& base = chain.levels[0];
        for (size_t l = 1; l < chain.levels.size(); ++l) {
            const Image& level = chain.levels[l];
            if (level.width() != std::max(1, base.width() >> l) ||
                level.height() != std::max(1, base.height() >> l) ||
                level.channels() != base.channels())
                return outputError(chain.path, "mip level " + std::to_string(l) +
                                                   " does not halve the level above");
        }
        const std::string ext = lowerExtension(chain.path);
        if (ext == ".hdr" && base.channels() != 3)
            return outputError(chain.path,
                               "Radiance HDR holds exactly three channels, this chain has " +
                                   std::to_string(base.channels()));
        const int levelCount = int(chain.levels.size());
        const std::vector<std::string> names = mipChainFiles(chain.path, levelCount);
        for (size_t f = 0; f < names.size(); ++f) {
            const std::string temporary = files.stage(names[f]).temporaryPath().string();
            const std::span<const Image> levels =
                names.size() == 1 ? std::span<const Image>(chain.levels)
                                  : std::span<const Image>(chain.levels).subspan(f, 1);
            MESO_TRY(writeImageFile(temporary, names[f], levels, chain.options, true,
                                    names.size() == 1 ? 0 : int(f), levelCount));
        }
    }
    return files.commit();
}

Result<std::vector<Image>> readMipLevels(const std::string& path) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) return inputError(path, "file not found");
    if (hasBlockTextureSignature(path)) {
        Result<BlockTexture> texture = readBlockTexture(path);
        if (!texture) return texture.error();
        return decodeBlockTexture(*texture, path);
    }
    if (!holdsMipLevels(path)) {
        Result<LoadedImage> image = readImage(path);
        if (!image) return image.error();
        return std::vector<Image>{std::move(image->image)};
    }
    return readLevelsThroughOiio(path);
}

} // namespace meso
