// meso_oiio.so: meso's image files through OpenImageIO, loaded on demand (io/oiio_backend.h).
#include <meso/io/oiio_backend.h>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <memory>

namespace meso {

namespace {

// Formats without free-form attributes (TIFF, TGA) carry meso's metadata as JSON in the image
// description, after this prefix.
constexpr const char* kDescriptionPrefix = "meso-metadata:";

std::string lastOiioError() {
    std::string message = OIIO::geterror();
    // OpenImageIO errors can span lines; the CLI prints one.
    std::replace(message.begin(), message.end(), '\n', ' ');
    while (!message.empty() && message.back() == ' ') message.pop_back();
    return message;
}

std::string withReason(const std::string& what, const std::string& why) {
    return what + (why.empty() ? "" : ": " + why);
}

Result<LoadedImage> readImage(const std::string& path) {
    // Data maps keep alpha as stored: never premultiply on read.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto input = OIIO::ImageInput::open(path, &config);
    if (!input) return inputError(path, withReason("cannot read image", lastOiioError()));
    const OIIO::ImageSpec& spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0) return inputError(path, "image has no pixels");
    if (spec.width > kMaxImageSide || spec.height > kMaxImageSide)
        return inputError(path, "image is " + std::to_string(spec.width) + "x" +
                                    std::to_string(spec.height) + ", larger than 32768 on a side");
    const int channels = std::min(spec.nchannels, 4);
    if (uint64_t(spec.width) * uint64_t(spec.height) * uint64_t(channels) * 4u > kMaxImageBytes)
        return inputError(path, "image is larger than 4 GiB decoded");

    LoadedImage loaded;
    loaded.info.format = input->format_name();
    loaded.info.isFloat = spec.format.is_floating_point();
    loaded.info.bitsPerChannel = int(spec.format.size()) * 8;
    if (spec.get_int_attribute("oiio:BitsPerSample", 0) > 0 && !loaded.info.isFloat)
        loaded.info.bitsPerChannel = spec.get_int_attribute("oiio:BitsPerSample");
    loaded.info.colorSpaceTag = spec.get_string_attribute("oiio:ColorSpace");
    for (const OIIO::ParamValue& p : spec.extra_attribs) {
        const std::string name = p.name().string();
        if (name.rfind("meso:", 0) == 0) loaded.info.metadata[name.substr(5)] = p.get_string();
    }
    const std::string description = spec.get_string_attribute("ImageDescription");
    if (description.rfind(kDescriptionPrefix, 0) == 0) {
        const nlohmann::json j = nlohmann::json::parse(
            description.substr(std::strlen(kDescriptionPrefix)), nullptr, false);
        if (j.is_object())
            for (const auto& [key, value] : j.items())
                if (value.is_string()) loaded.info.metadata.emplace(key, value.get<std::string>());
    }
    loaded.image = Image(spec.width, spec.height, channels);
    if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, loaded.image.data()))
        return inputError(path, withReason("cannot decode image", input->geterror()));
    input->close();
    return loaded;
}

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

OIIO::ImageSpec specFor(const Image& image, const OiioWriteRequest& request, int level) {
    const std::string& ext = request.extension;
    const ImageWriteOptions& options = request.options;
    OIIO::ImageSpec spec(image.width(), image.height(), image.channels(),
                         pixelType(ext, options.bits));
    spec.attribute("oiio:ColorSpace", options.space == ColorSpace::kSrgb ? "sRGB" : "Linear");
    spec.attribute("Software", "meso " MESO_VERSION);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    std::map<std::string, std::string> metadata = options.metadata;
    if (request.mipChain) {
        metadata["mip_level"] = std::to_string(level);
        metadata["mip_levels"] = std::to_string(request.levelCount);
    }
    for (const auto& [key, value] : metadata) spec.attribute("meso:" + key, value);
    if (!metadata.empty())
        spec.attribute("ImageDescription", kDescriptionPrefix + nlohmann::json(metadata).dump());
    if (ext == ".exr") {
        spec.attribute("compression", "zip");
        // OpenImageIO stamps EXR headers with the current time unless a date is given, which
        // would make two runs of the same job differ in bytes: meso writes the Unix epoch.
        spec.attribute("DateTime", "1970:01:01 00:00:00");
    }
    const bool holdsLevels = ext == ".exr" || ext == ".tif" || ext == ".tiff";
    if (holdsLevels && request.levelCount > 1) {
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

Status writeImage(const std::string& temporaryPath, const std::string& reportedPath,
                  std::span<const Image> levels, const OiioWriteRequest& request) {
    auto output = OIIO::ImageOutput::create(temporaryPath);
    if (!output) return outputError(reportedPath, "cannot create image writer: " + lastOiioError());
    for (size_t i = 0; i < levels.size(); ++i) {
        const OIIO::ImageSpec spec = specFor(levels[i], request, request.firstLevel + int(i));
        // OpenImageIO's TIFF writer has no MIP mode: levels go in as subimages, which its
        // reader (and texture tools) take as the same chain.
        const auto append = output->supports("mipmap") ? OIIO::ImageOutput::AppendMIPLevel
                                                       : OIIO::ImageOutput::AppendSubimage;
        if (!output->open(temporaryPath, spec, i == 0 ? OIIO::ImageOutput::Create : append))
            return outputError(reportedPath, "cannot open for writing: " + output->geterror());
        if (!output->write_image(OIIO::TypeDesc::FLOAT, levels[i].data()))
            return outputError(reportedPath, "cannot write image: " + output->geterror());
    }
    if (!output->close())
        return outputError(reportedPath, "cannot finish image: " + output->geterror());
    return {};
}

Result<std::vector<Image>> readLevels(const std::string& path) {
    auto input = OIIO::ImageInput::open(path);
    if (!input) return inputError(path, withReason("cannot read image", lastOiioError()));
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

constexpr OiioBackend kBackend = {kOiioBackendVersion, readImage, writeImage, readLevels};

} // namespace

} // namespace meso

extern "C" __attribute__((visibility("default"))) const meso::OiioBackend* meso_oiio_backend() {
    return &meso::kBackend;
}
