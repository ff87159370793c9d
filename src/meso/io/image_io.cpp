#include <meso/io/image_io.h>

#include <meso/core/text.h>

#include <meso/core/atomic_file.h>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <cstring>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

namespace meso {

namespace {

constexpr const char* kDescriptionPrefix = "meso-metadata:";

std::string lastOiioError() {
    std::string message = OIIO::geterror();
    // OpenImageIO errors can span lines; the CLI prints one.
    std::replace(message.begin(), message.end(), '\n', ' ');
    while (!message.empty() && message.back() == ' ') message.pop_back();
    return message;
}

// Walks a PNG's chunks: a file cut short is refused here with a clear message, before libpng
// (which would print its own complaint on stderr) ever sees it.
Status checkPngStructure(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    const uint64_t size = uint64_t(in.tellg());
    in.seekg(0);
    unsigned char signature[8] = {};
    in.read(reinterpret_cast<char*>(signature), 8);
    static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (!in || std::memcmp(signature, kSignature, 8) != 0) return {}; // not a PNG: OIIO decides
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

} // namespace

bool isWritableImageExtension(const std::string& path) {
    static const char* kExtensions[] = {".png", ".tga", ".tif", ".tiff", ".exr", ".hdr"};
    const std::string ext = lowerExtension(path);
    return std::any_of(std::begin(kExtensions), std::end(kExtensions),
                       [&](const char* e) { return ext == e; });
}

Result<LoadedImage> readImage(const std::string& path, ColorSpace space) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) return inputError(path, "file not found");
    if (std::filesystem::is_directory(path, error)) return inputError(path, "is a directory");
    MESO_TRY(checkPngStructure(path));
    // Data maps keep alpha as stored: never premultiply on read.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto input = OIIO::ImageInput::open(path, &config);
    if (!input) {
        const std::string why = lastOiioError();
        return inputError(path, "cannot read image" + (why.empty() ? "" : ": " + why));
    }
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
    // Formats without free-form attributes (TIFF, TGA) carry meso's metadata as JSON in the
    // image description.
    const std::string description = spec.get_string_attribute("ImageDescription");
    if (description.rfind(kDescriptionPrefix, 0) == 0) {
        const nlohmann::json j = nlohmann::json::parse(
            description.substr(std::strlen(kDescriptionPrefix)), nullptr, false);
        if (j.is_object())
            for (const auto& [key, value] : j.items())
                if (value.is_string()) loaded.info.metadata.emplace(key, value.get<std::string>());
    }

    loaded.image = Image(spec.width, spec.height, channels);
    if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, loaded.image.data())) {
        const std::string why = input->geterror();
        return inputError(path, "cannot decode image" + (why.empty() ? "" : ": " + why));
    }
    input->close();
    for (float v : loaded.image.values())
        if (!std::isfinite(v)) return inputError(path, "image contains NaN or infinite values");

    if (space == ColorSpace::kSrgb && !loaded.info.isFloat) {
        const int colourChannels = std::min(channels, 3);
        float* data = loaded.image.data();
        for (size_t i = 0, n = loaded.image.pixelCount(); i < n; ++i)
            for (int c = 0; c < colourChannels; ++c)
                data[i * size_t(channels) + size_t(c)] =
                    srgbToLinear(data[i * size_t(channels) + size_t(c)]);
    }
    return loaded;
}

Status writeImage(const std::string& path, const Image& image, const ImageWriteOptions& options) {
    if (!isWritableImageExtension(path))
        return outputError(path, "unknown image extension (use .png, .tga, .tif, .exr or .hdr)");
    if (image.empty()) return outputError(path, "image is empty");
    const std::string ext = lowerExtension(path);
    OIIO::TypeDesc type = OIIO::TypeDesc::UINT8;
    if (ext == ".exr" || ext == ".hdr")
        type = options.bits == 16 ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT;
    else if (options.bits == 16)
        type = OIIO::TypeDesc::UINT16;
    else if (options.bits == 32)
        type = ext == ".tif" || ext == ".tiff" ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT16;
    if (ext == ".tga" && type == OIIO::TypeDesc::UINT16) type = OIIO::TypeDesc::UINT8;
    if (ext == ".hdr" && image.channels() != 3)
        return outputError(path, "Radiance HDR holds exactly three channels");

    // Integer files hold the encoded values: apply the sRGB curve first for colour data.
    const bool encodeSrgb = options.space == ColorSpace::kSrgb && !type.is_floating_point();
    Image encoded;
    const Image* source = &image;
    if (encodeSrgb) {
        encoded = image;
        const int channels = image.channels();
        float* data = encoded.data();
        for (size_t i = 0, n = encoded.pixelCount(); i < n; ++i)
            for (int c = 0; c < std::min(channels, 3); ++c)
                data[i * size_t(channels) + size_t(c)] =
                    linearToSrgb(data[i * size_t(channels) + size_t(c)]);
        source = &encoded;
    }

    OIIO::ImageSpec spec(image.width(), image.height(), image.channels(), type);
    spec.attribute("oiio:ColorSpace", options.space == ColorSpace::kSrgb ? "sRGB" : "Linear");
    spec.attribute("Software", "meso " MESO_VERSION);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    for (const auto& [key, value] : options.metadata) spec.attribute("meso:" + key, value);
    if (!options.metadata.empty())
        spec.attribute("ImageDescription",
                       kDescriptionPrefix + nlohmann::json(options.metadata).dump());
    if (ext == ".png") spec.attribute("png:compressionLevel", 3);
    if (ext == ".exr") spec.attribute("compression", "zip");

    AtomicFile file(path);
    auto output = OIIO::ImageOutput::create(file.temporaryPath().string());
    if (!output) return outputError(path, "cannot create image writer: " + lastOiioError());
    if (!output->open(file.temporaryPath().string(), spec))
        return outputError(path, "cannot open for writing: " + output->geterror());
    if (!output->write_image(OIIO::TypeDesc::FLOAT, source->data()))
        return outputError(path, "cannot write image: " + output->geterror());
    if (!output->close()) return outputError(path, "cannot finish image: " + output->geterror());
    return file.commit();
}

} // namespace meso
