#include <meso/io/mip_chain_io.h>

#include <meso/core/text.h>

#include <meso/core/atomic_file.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>

namespace meso {

namespace {

// The same choice of pixel type as writeImage.
OIIO::TypeDesc pixelType(const std::string& ext, int bits) {
    OIIO::TypeDesc type = OIIO::TypeDesc::UINT8;
    if (ext == ".exr" || ext == ".hdr")
        type = bits == 16 ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT;
    else if (bits == 16)
        type = OIIO::TypeDesc::UINT16;
    else if (bits == 32)
        type = ext == ".tif" || ext == ".tiff" ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT16;
    if (ext == ".tga" && type == OIIO::TypeDesc::UINT16) type = OIIO::TypeDesc::UINT8;
    return type;
}

Image encodedForFile(const Image& image, const ImageWriteOptions& options, OIIO::TypeDesc type) {
    if (options.space != ColorSpace::kSrgb || type.is_floating_point()) return image;
    Image encoded = image;
    const int channels = image.channels();
    for (size_t i = 0, n = encoded.pixelCount(); i < n; ++i)
        for (int c = 0; c < std::min(channels, 3); ++c)
            encoded.data()[i * size_t(channels) + size_t(c)] =
                linearToSrgb(encoded.data()[i * size_t(channels) + size_t(c)]);
    return encoded;
}

bool extensionHoldsLevels(const std::string& ext) {
    return ext == ".exr" || ext == ".tif" || ext == ".tiff";
}

OIIO::ImageSpec specFor(const Image& image, const ImageWriteOptions& options, OIIO::TypeDesc type,
                        const std::string& ext, int level, int levelCount) {
    OIIO::ImageSpec spec(image.width(), image.height(), image.channels(), type);
    spec.attribute("oiio:ColorSpace", options.space == ColorSpace::kSrgb ? "sRGB" : "Linear");
    spec.attribute("Software", "meso " MESO_VERSION);
    for (const auto& [key, value] : options.metadata) spec.attribute("meso:" + key, value);
    spec.attribute("meso:mip_level", std::to_string(level));
    spec.attribute("meso:mip_levels", std::to_string(levelCount));
    if (ext == ".png") spec.attribute("png:compressionLevel", 3);
    if (ext == ".exr") spec.attribute("compression", "zip");
    if (extensionHoldsLevels(ext) && levelCount > 1) {
        // Tiled storage is what OpenEXR requires for levels; TIFF takes it too.
        spec.tile_width = 64, spec.tile_height = 64, spec.tile_depth = 1;
        spec.attribute("textureformat", "Plain Texture");
        if (ext == ".exr") {
            spec.attribute("openexr:levelmode", 1);    // MIPMAP_LEVELS
            spec.attribute("openexr:roundingmode", 0); // ROUND_DOWN
        }
    }
    return spec;
}

Status writeOneFile(const std::string& target, const std::string& temporary,
                    std::span<const Image> levels, const ImageWriteOptions& options, int firstLevel,
                    int levelCount) {
    const std::string ext = lowerExtension(target);
    const OIIO::TypeDesc type = pixelType(ext, options.bits);
    auto output = OIIO::ImageOutput::create(temporary);
    if (!output) return outputError(target, "cannot create image writer: " + OIIO::geterror());
    for (size_t i = 0; i < levels.size(); ++i) {
        const Image encoded = encodedForFile(levels[i], options, type);
        const OIIO::ImageSpec spec =
            specFor(levels[i], options, type, ext, firstLevel + int(i), levelCount);
        // OpenImageIO's TIFF writer has no MIP mode: levels go in as subimages, which its
        // reader (and maketx's convention) present as MIP levels of a "Plain Texture".
        const auto append = output->supports("mipmap") ? OIIO::ImageOutput::AppendMIPLevel
                                                       : OIIO::ImageOutput::AppendSubimage;
        const auto mode = i == 0 ? OIIO::ImageOutput::Create : append;
        if (!output->open(temporary, spec, mode))
            return outputError(target, "cannot open for writing: " + output->geterror());
        if (!output->write_image(OIIO::TypeDesc::FLOAT, encoded.data()))
            return outputError(target, "cannot write image: " + output->geterror());
    }
    if (!output->close()) return outputError(target, "cannot finish image: " + output->geterror());
    return {};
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
    std::vector<std::unique_ptr<AtomicFile>> files;
    for (const MipChainOutput& chain : chains) {
        if (!isWritableImageExtension(chain.path))
            return outputError(chain.path,
                               "unknown image extension (use .png, .tga, .tif, .exr or .hdr)");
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
            files.push_back(std::make_unique<AtomicFile>(names[f]));
            const std::string temporary = files.back()->temporaryPath().string();
            const std::span<const Image> levels =
                names.size() == 1 ? std::span<const Image>(chain.levels)
                                  : std::span<const Image>(chain.levels).subspan(f, 1);
            MESO_TRY(writeOneFile(names[f], temporary, levels, chain.options,
                                  names.size() == 1 ? 0 : int(f), levelCount));
        }
    }
    for (auto& file : files) MESO_TRY(file->commit());
    return {};
}

Result<std::vector<Image>> readMipLevels(const std::string& path) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) return inputError(path, "file not found");
    auto input = OIIO::ImageInput::open(path);
    if (!input) return inputError(path, "cannot read image: " + OIIO::geterror());
    std::vector<Image> levels;
    for (int level = 0; input->seek_subimage(0, level); ++level) {
        const OIIO::ImageSpec& spec = input->spec();
        const int channels = std::min(spec.nchannels, 4);
        Image image(spec.width, spec.height, channels);
        if (!input->read_image(0, level, 0, channels, OIIO::TypeDesc::FLOAT, image.data()))
            return inputError(path, "cannot decode mip level " + std::to_string(level) + ": " +
                                        input->geterror());
        levels.push_back(std::move(image));
    }
    if (levels.empty()) return inputError(path, "image has no levels");
    return levels;
}

} // namespace meso
