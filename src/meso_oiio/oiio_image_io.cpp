// meso_oiio.so: meso's image files through OpenImageIO, loaded on demand (io/image/oiio_backend.h).
#include <meso/io/image/oiio_backend.h>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <memory>
#include <vector>

namespace meso {

namespace {

// Formats without free-form attributes (TIFF, TGA) carry meso's metadata as JSON in the image
// description, after this prefix.
constexpr const char* kDescriptionPrefix = "meso-metadata:";

// OpenImageIO gathers one line per failure (a damaged TIFF gives one per strip); meso's error
// is one line: the first.
std::string firstLine(std::string message) {
    message.erase(std::min(message.find('\n'), message.size()));
    while (!message.empty() && message.back() == ' ') message.pop_back();
    return message;
}

std::string lastOiioError() { return firstLine(OIIO::geterror()); }

std::string withReason(const std::string& what, const std::string& why) {
    return what + (why.empty() ? "" : ": " + why);
}

// OpenImageIO's name for the format that a file's first bytes announce, among those meso
// documents (TGA has no signature); empty for others.
std::string formatBySignature(const std::string& path) {
    unsigned char head[10] = {};
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) return {};
    const size_t n = std::fread(head, 1, sizeof head, file);
    std::fclose(file);
    const auto starts = [&](const char* magic, size_t length) {
        return n >= length && std::memcmp(head, magic, length) == 0;
    };
    if (starts("II*\0", 4) || starts("MM\0*", 4) || starts("II+\0", 4) || starts("MM\0+", 4))
        return "tiff";
    if (starts("\x76\x2f\x31\x01", 4)) return "openexr";
    if (starts("\xff\xd8\xff", 3)) return "jpeg";
    if (starts("#?RADIANCE", 10) || starts("#?RGBE", 6)) return "hdr";
    return {};
}

// The reader of the format the file's signature names, else of its extension's format, opened.
// Never OpenImageIO's fallback, which hands a file that reader cannot open to every reader it
// has: a damaged TIFF would reach FFmpeg, LibRaw, DCMTK, OpenVDB and twenty more decoders meso
// never means to use.
Result<std::unique_ptr<OIIO::ImageInput>> openInput(const std::string& path,
                                                    const OIIO::ImageSpec& config) {
    static const bool kNoFallback = OIIO::attribute("try_all_readers", 0);
    (void)kNoFallback;
    const std::string format = formatBySignature(path);
    auto input = OIIO::ImageInput::create(format.empty() ? path : format);
    if (!input) return inputError(path, withReason("cannot read image", lastOiioError()));
    OIIO::ImageSpec spec;
    if (!input->open(path, spec, config))
        return inputError(path, withReason("cannot read image", firstLine(input->geterror())));
    return input;
}

// The most that meso decodes at a time, as a band of rows.
constexpr int64_t kBandBytes = int64_t(64) << 20;

// The header's sizes, before meso allocates for them: OpenImageIO passes them on as the file
// states them (and its TIFF reader decodes strips that lie past the end of the file as if they
// were there). A volume (depth > 1) would decode more slices than meso's 2D buffer holds.
Status checkSize(const std::string& path, const OIIO::ImageSpec& spec) {
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        return inputError(path, "image has no pixels");
    if (spec.depth > 1)
        return inputError(path, "image is a volume of " + std::to_string(spec.depth) +
                                    " slices; meso reads 2D images");
    if (spec.width > kMaxImageSide || spec.height > kMaxImageSide)
        return inputError(path, "image is " + std::to_string(spec.width) + "x" +
                                    std::to_string(spec.height) + ", larger than 32768 on a side");
    const uint64_t channels = uint64_t(std::min(spec.nchannels, 4));
    const uint64_t imageBytes = uint64_t(spec.width) * uint64_t(spec.height) * channels * 4u;
    if (imageBytes > kMaxImageBytes) return inputError(path, "image is larger than 4 GiB decoded");
    std::error_code error;
    const uint64_t fileBytes = std::filesystem::file_size(path, error);
    if (!error && imageBytes > kMinRatioCheckedBytes &&
        imageBytes / kMaxDecodedPerFileByte > fileBytes)
        return inputError(path, "image claims " + std::to_string(spec.width) + "x" +
                                    std::to_string(spec.height) + " pixels in " +
                                    std::to_string(fileBytes) + " bytes; the file is damaged");
    // A row of tiles is decoded at a time; real files use tiles of 16 to 512 pixels on a side.
    const uint64_t tileRowBytes =
        uint64_t(spec.tile_width > 0 ? std::max(spec.tile_height, 1) : 0) * uint64_t(spec.width) *
        spec.pixel_bytes(true);
    if (tileRowBytes > uint64_t(4 * kBandBytes))
        return inputError(path, "image tiles of " + std::to_string(spec.tile_width) + "x" +
                                    std::to_string(spec.tile_height) +
                                    " make rows of tiles over 256 MB");
    return {};
}

// OpenImageIO's TGA reader allocates the whole image before it decodes a byte. A TGA pixel
// takes at least 2 bytes per 128 (an RLE packet: 1 byte of count, 1 of value), so a file that
// claims more pixels than 64 per byte of it is damaged.
Status checkTgaHolds(const std::string& path, const OIIO::ImageInput& input) {
    if (std::strcmp(input.format_name(), "targa") != 0) return {};
    std::error_code error;
    const uint64_t bytes = std::filesystem::file_size(path, error);
    const uint64_t pixels = uint64_t(input.spec().width) * uint64_t(input.spec().height);
    if (!error && pixels > 64 * bytes)
        return inputError(path, "TGA file of " + std::to_string(bytes) + " bytes cannot hold " +
                                    std::to_string(input.spec().width) + "x" +
                                    std::to_string(input.spec().height) + " pixels");
    return {};
}

// The current subimage's `level` (checked by checkSize) as float32, decoded in bands (of about
// 64 MB) of the file's own pixel types, each converted as it arrives. OpenImageIO's read_image
// to FLOAT converts through a 64 MB buffer of its own whatever the image's size; and the image
// is allocated (and zeroed) only once its first band has decoded. Errors say "cannot decode
// <what>".
Result<Image> decodeLevel(OIIO::ImageInput& input, int level, const std::string& path,
                          const std::string& what) {
    const OIIO::ImageSpec& spec = input.spec();
    const int channels = std::min(spec.nchannels, 4);
    const bool perChannel = !spec.channelformats.empty(); // OpenEXR may mix half and float
    const int64_t pixelBytes = int64_t(spec.pixel_bytes(0, channels, true));
    const int64_t rowBytes = int64_t(spec.width) * pixelBytes;
    // A tiled file goes one row of tiles at a time (as read_image does); scan lines in bands of
    // whole strips where strips are of a sane size, so that none is decoded twice.
    const bool tiled = spec.tile_width > 0 && spec.tile_height > 0;
    const int64_t strip = spec.get_int_attribute("tiff:RowsPerStrip", 1);
    // OpenImageIO 2.4 reads a range of whole TIFF strips through a buffer of a whole strip per
    // strip, sized in 32-bit arithmetic (width x channels x rows per strip) before it reads one:
    // a damaged file whose strips claim more rows than the image has makes it ask for up to
    // petabytes, and throw. Such a file is read a scan line at a time, a path that sizes nothing.
    const bool oddStrips =
        strip < 1 || strip > spec.height ||
        int64_t(spec.width) * spec.nchannels * strip > int64_t(std::numeric_limits<int>::max());
    const auto bandRows = [&](int64_t budget) {
        if (tiled) return std::min<int64_t>(spec.tile_height, spec.height);
        if (oddStrips) return int64_t(1);
        const int64_t rows = std::clamp<int64_t>(budget / rowBytes, 1, spec.height);
        const int64_t whole = std::min<int64_t>((rows + strip - 1) / strip * strip, spec.height);
        return strip > 1 && whole * rowBytes <= 4 * kBandBytes ? whole : rows;
    };
    // What opening the file left in the error record is not a failure of the decode.
    (void)input.geterror();
    // The first band is small: a damaged header that claims gigabytes costs about a megabyte.
    const int64_t fullRows = bandRows(kBandBytes);
    int64_t rows = bandRows(int64_t(1) << 20);
    // Not zeroed: the decoder writes every byte that is converted.
    std::unique_ptr<unsigned char[]> band(new unsigned char[size_t(rows * rowBytes)]);
    const OIIO::stride_t outPixel = channels * OIIO::stride_t(sizeof(float));
    Image image;
    for (int y = 0; y < spec.height; y += int(rows)) {
        if (!image.empty() && rows < fullRows) {
            rows = fullRows;
            band.reset(new unsigned char[size_t(rows * rowBytes)]);
        }
        const int n = int(std::min<int64_t>(rows, spec.height - y));
        const int y0 = spec.y + y;
        const bool ok =
            tiled ? input.read_tiles(0, level, spec.x, spec.x + spec.width, y0, y0 + n, spec.z,
                                     spec.z + 1, 0, channels, OIIO::TypeDesc::UNKNOWN, band.get())
                  : input.read_scanlines(0, level, y0, y0 + n, spec.z, 0, channels,
                                         OIIO::TypeDesc::UNKNOWN, band.get());
        // OpenImageIO's TIFF reader goes on past a strip it cannot read (zeros in its place)
        // and reports failure only at the end: a failure recorded in a band ends the decode.
        if (!ok || input.has_error())
            return inputError(path,
                              withReason("cannot decode " + what, firstLine(input.geterror())));
        if (image.empty()) image = Image(spec.width, spec.height, channels);
        // One conversion for the band, or one per channel where the types differ.
        size_t offset = 0;
        for (int c = 0; c < channels; c += perChannel ? 1 : channels) {
            const OIIO::TypeDesc type = perChannel ? spec.channelformats[size_t(c)] : spec.format;
            if (!OIIO::convert_image(
                    perChannel ? 1 : channels, spec.width, n, 1, band.get() + offset, type,
                    pixelBytes, rowBytes, OIIO::AutoStride, image.row(y).data() + c,
                    OIIO::TypeDesc::FLOAT, outPixel, outPixel * spec.width, OIIO::AutoStride))
                return inputError(path, "cannot decode " + what + ": no conversion from " +
                                            std::string(type.c_str()));
            offset += type.size();
        }
    }
    return image;
}

Result<LoadedImage> readImageFile(const std::string& path) {
    // Data maps keep alpha as stored: never premultiply on read.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    Result<std::unique_ptr<OIIO::ImageInput>> opened = openInput(path, config);
    if (!opened) return opened.error();
    const std::unique_ptr<OIIO::ImageInput>& input = *opened;
    const OIIO::ImageSpec& spec = input->spec();
    MESO_TRY(checkSize(path, spec));
    MESO_TRY(checkTgaHolds(path, *input));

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
    Result<Image> image = decodeLevel(*input, 0, path, "image");
    if (!image) return image.error();
    loaded.image = std::move(*image);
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
            return outputError(reportedPath,
                               "cannot open for writing: " + firstLine(output->geterror()));
        if (!output->write_image(OIIO::TypeDesc::FLOAT, levels[i].data()))
            return outputError(reportedPath,
                               "cannot write image: " + firstLine(output->geterror()));
    }
    if (!output->close())
        return outputError(reportedPath, "cannot finish image: " + firstLine(output->geterror()));
    return {};
}

Result<std::vector<Image>> readLevelsFile(const std::string& path) {
    Result<std::unique_ptr<OIIO::ImageInput>> opened = openInput(path, OIIO::ImageSpec());
    if (!opened) return opened.error();
    const std::unique_ptr<OIIO::ImageInput>& input = *opened;
    std::vector<Image> levels;
    for (int level = 0; input->seek_subimage(0, level); ++level) {
        const OIIO::ImageSpec& spec = input->spec();
        MESO_TRY(checkSize(path, spec));
        MESO_TRY(checkTgaHolds(path, *input));
        Result<Image> image =
            decodeLevel(*input, level, path, "mip level " + std::to_string(level));
        if (!image) return image.error();
        levels.push_back(std::move(*image));
    }
    if (levels.empty()) return inputError(path, "image has no levels");
    return levels;
}

// An exception out of OpenImageIO or a codec under it (std::bad_alloc for a size a damaged file
// states) becomes the file's error instead of ending meso.
Result<LoadedImage> readImage(const std::string& path) {
    try {
        return readImageFile(path);
    } catch (const std::exception& e) {
        return inputError(path, withReason("cannot read image", e.what()));
    }
}

Result<std::vector<Image>> readLevels(const std::string& path) {
    try {
        return readLevelsFile(path);
    } catch (const std::exception& e) {
        return inputError(path, withReason("cannot read image", e.what()));
    }
}

constexpr OiioBackend kBackend = {kOiioBackendVersion, readImage, writeImage, readLevels};

} // namespace

} // namespace meso

extern "C" __attribute__((visibility("default"))) const meso::OiioBackend* meso_oiio_backend() {
    return &meso::kBackend;
}
