#include <meso/io/image/normal_map_file.h>

#include <meso/core/text.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace meso {

Result<Encoding> detectEncoding(const LoadedImage& loaded, const std::string& path) {
    const auto stated = loaded.info.metadata.find("encoding");
    if (stated != loaded.info.metadata.end()) {
        const std::optional<Encoding> e = parseEncoding(stated->second);
        if (!e)
            return inputError(path, "unknown encoding '" + stated->second + "' in meso:encoding");
        return *e;
    }
    if (loaded.info.isFloat) return Encoding::kFloat32;
    const bool wide = loaded.info.bitsPerChannel > 8;
    const int channels = loaded.image.empty() ? loaded.codes8.channels() : loaded.image.channels();
    if (channels == 2) return wide ? Encoding::kRg16 : Encoding::kRg8;
    return wide ? Encoding::kRgb16 : Encoding::kRgb8;
}

GreenConvention statedGreen(const LoadedImage& loaded) {
    const auto stated = loaded.info.metadata.find("green");
    if (stated == loaded.info.metadata.end()) return GreenConvention::kUnknown;
    if (stated->second == "+y (OpenGL)") return GreenConvention::kOpenGl;
    if (stated->second == "-y (DirectX)") return GreenConvention::kDirectX;
    return parseGreen(stated->second).value_or(GreenConvention::kUnknown);
}

std::optional<NormalMapKind> statedNormalMapKind(const LoadedImage& loaded) {
    const auto& metadata = loaded.info.metadata;
    const auto map = metadata.find("map");
    if (map != metadata.end() && map->second == "normal") return NormalMapKind::kTangentSpace;
    if (map != metadata.end() && map->second == "object-normal") return NormalMapKind::kObjectSpace;
    if (metadata.count("tangent_space")) return NormalMapKind::kTangentSpace;
    return std::nullopt;
}

Status checkEncodingFile(const std::string& path, Encoding encoding) {
    const std::string ext = lowerExtension(path);
    const EncodingInfo& info = encodingInfo(encoding);
    const auto oneOf = [&](std::initializer_list<const char*> list) {
        return std::any_of(list.begin(), list.end(), [&](const char* e) { return ext == e; });
    };
    if (info.fileBits == 8 && !oneOf({".png", ".tga", ".tif", ".tiff", ".exr"}))
        return outputError(path, std::string(info.name) + " needs .png, .tga, .tif or .exr");
    if (info.fileBits == 16 && !oneOf({".png", ".tif", ".tiff"}))
        return outputError(path, std::string(info.name) +
                                     " holds 16-bit codes: write .png or .tif (.exr would store "
                                     "half floats and lose bits)");
    if (info.fileBits == 32 && !oneOf({".exr", ".tif", ".tiff"}))
        return outputError(path, "float32 needs .exr or .tif");
    return {};
}

Status writeNormalMapFile(const std::string& path, const Image& codes, Encoding encoding,
                          GreenConvention green, std::map<std::string, std::string> extra) {
    MESO_TRY(checkEncodingFile(path, encoding));
    ImageWriteOptions options;
    options.bits = encodingInfo(encoding).fileBits;
    options.metadata = std::move(extra);
    options.metadata["encoding"] = encodingInfo(decodingEncoding(encoding)).name;
    if (green != GreenConvention::kUnknown) options.metadata["green"] = toString(green);
    return writeImage(path, codes, options);
}

namespace {

// The kind and green convention the file states, else the guess's.
void takeStated(const LoadedImage& loaded, NormalMapGuess guess, NormalMapFile& file) {
    file.guess = guess;
    if (const std::optional<NormalMapKind> kind = statedNormalMapKind(loaded))
        file.guess.kind = *kind;
    const GreenConvention stated = statedGreen(loaded);
    file.greenStated = stated != GreenConvention::kUnknown;
    file.green = file.greenStated ? stated : file.guess.green;
}

} // namespace

Result<NormalMapFile> readNormalMapFile(const std::string& path, std::optional<Encoding> encoding,
                                        NormalMapDecode decode) {
    const bool codesOnly = decode == NormalMapDecode::kCodesWhereEnough;
    Result<LoadedImage> loaded = codesOnly ? readImageCodes8(path) : readImage(path);
    if (!loaded) return loaded.error();
    NormalMapFile file;
    if (encoding) {
        file.encoding = *encoding;
    } else {
        Result<Encoding> detected = detectEncoding(*loaded, path);
        if (!detected) return detected.error();
        file.encoding = *detected;
    }
    const Encoding decoding = decodingEncoding(file.encoding);
    if (!loaded->codes8.empty()) { // an 8-bit PNG: kept as codes where rgb8 reads them
        if (decoding == Encoding::kRgb8 && loaded->codes8.channels() >= 3) {
            takeStated(*loaded, guessNormalMap(loaded->codes8), file);
            file.codes8 = std::move(loaded->codes8);
            return file;
        }
        loaded->image = loaded->codes8.toImage();
        loaded->codes8 = {};
    }
    // Integer files hold values in [0, 1] only, so rgb codes need no range check.
    const bool rgbCodes = (decoding == Encoding::kRgb8 || decoding == Encoding::kRgb16) &&
                          !loaded->info.isFloat && loaded->image.channels() >= 3;
    if (!codesOnly || !rgbCodes) {
        Result<Image> normals = decodeNormalMap(loaded->image, decoding, path);
        if (!normals) return normals.error();
        file.normals = std::move(*normals);
    }
    // The guess works on rgb-style codes: re-encode the decoded vectors as rgb16 for it.
    takeStated(*loaded,
               guessNormalMap(encodingInfo(file.encoding).twoComponent ||
                                      file.encoding == Encoding::kFloat32
                                  ? encodeNormalMap(file.normals, Encoding::kRgb16)
                                  : loaded->image),
               file);
    file.codes = std::move(loaded->image);
    return file;
}

std::optional<GreenConvention> parseGreen(std::string_view name) {
    if (name == "gl") return GreenConvention::kOpenGl;
    if (name == "dx") return GreenConvention::kDirectX;
    return std::nullopt;
}

} // namespace meso
