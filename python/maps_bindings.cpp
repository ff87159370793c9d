// Maps as arrays: writing images, normal-map encodings and the green flip, integration back to
// heights, and gloss-preserving mip chains.
#include "bindings.h"

#include <meso/filter/color_mips.h>
#include <meso/filter/normal_mips.h>
#include <meso/io/image/image_io.h>
#include <meso/maps/block_compression.h>
#include <meso/maps/dither.h>
#include <meso/maps/encoding.h>
#include <meso/maps/green_flip.h>
#include <meso/maps/normal_to_height.h>

#include <pybind11/stl.h>

#include <map>
#include <optional>
#include <string>

namespace meso::python {

namespace {

Encoding encodingNamed(const std::string& name) {
    const std::optional<Encoding> encoding = parseEncoding(name);
    if (!encoding) raise(usageError("unknown encoding '" + name + "'"));
    return *encoding;
}

GreenConvention greenNamed(const std::string& y) {
    if (y != "gl" && y != "dx") raise(usageError("y is gl or dx, not " + y));
    return y == "dx" ? GreenConvention::kDirectX : GreenConvention::kOpenGl;
}

} // namespace

void bindMaps(py::module_& m) {
    m.def(
        "write_image",
        [](const std::string& path, const Array& image, int bits,
           const std::map<std::string, std::string>& metadata, const std::string& blockFormat,
           int zstd) {
            ImageWriteOptions options;
            options.bits = bits;
            options.metadata = metadata;
            if (blockFormat != "auto") {
                const std::optional<BlockFormat> format = parseBlockFormat(blockFormat);
                if (!format || !blockFormatInfo(*format).encodable)
                    raise(usageError("unknown block format '" + blockFormat + "'"));
                options.blockFormat = format;
            }
            if (zstd < 0 || zstd > 22) raise(usageError("zstd takes a level from 0 to 22"));
            options.zstdLevel = zstd;
            const Image pixels = fromArray(image);
            Status written;
            {
                py::gil_scoped_release release;
                written = writeImage(path, pixels, options);
            }
            check(written);
        },
        py::arg("path"), py::arg("image"), py::arg("bits") = 8,
        py::arg("metadata") = std::map<std::string, std::string>{},
        py::arg("block_format") = "auto", py::arg("zstd") = 0,
        "Writes a float32 array (height, width[, channels]) to `path`, format by extension "
        "(PNG, EXR, TIFF, TGA, DDS, KTX2, ...), atomically; values in [0, 1] for integer "
        "formats; bits 8 or 16 (integer files) or 16 / 32 (float files); metadata is stored as "
        "meso:<key> where the format allows. DDS / KTX2: block_format bc1, bc3, bc4, bc5, bc6h, "
        "bc6h_sf, bc7 or astc4x4 .. astc12x12 (KTX2 only; auto: bc5 for tangent-space normals, "
        "bc4 for one channel, bc7 otherwise), zstd a KTX2 supercompression level (0: none).");

    m.def(
        "encode_normal_map",
        [](const Array& normals, const std::string& encoding, const std::string& dither) {
            const std::optional<Dither> d = parseDither(dither);
            if (!d) raise(usageError("unknown dither '" + dither + "'"));
            const Image vectors = fromArray(normals);
            if (vectors.channels() < 3) raise(usageError("normals need three channels"));
            const Encoding e = encodingNamed(encoding);
            Image codes;
            {
                py::gil_scoped_release release;
                codes = encodeNormalMap(vectors, e, *d);
            }
            return toArray(codes);
        },
        py::arg("normals"), py::arg("encoding") = "rgb8", py::arg("dither") = "none",
        "Codes in [0, 1] (as an integer file holds them divided by its maximum) of unit normals "
        "(height, width, 3) in an encoding: rgb8, rgb16, rgb10a2, rg8, rg16, oct16, oct24, oct32 "
        "(and -precise), float32; as `meso convert --encoding` writes them.");

    m.def(
        "decode_normal_map",
        [](const Array& codes, const std::string& encoding) {
            const Image image = fromArray(codes);
            const Encoding e = encodingNamed(encoding);
            Result<Image> normals = [&] {
                py::gil_scoped_release release;
                return decodeNormalMap(image, decodingEncoding(e));
            }();
            return toArray(unwrap(std::move(normals)));
        },
        py::arg("codes"), py::arg("encoding") = "rgb8",
        "Unit normals (height, width, 3) of a normal map's codes in [0, 1] (read_image's "
        "values) in an encoding; values outside the encoding's range are a meso.InputError.");

    m.def(
        "flip_green",
        [](const Array& normals) {
            Image vectors = fromArray(normals);
            if (vectors.channels() < 3) raise(usageError("normals need three channels"));
            flipGreen(vectors);
            return toArray(vectors);
        },
        py::arg("normals"),
        "The normals with y negated: an OpenGL (+Y) map as DirectX (-Y) and back.");

    m.def(
        "normal_to_height",
        [](const Array& normals, const std::string& method, const std::string& y) {
            NormalToHeightSettings settings;
            const std::optional<Integration> integration = parseIntegration(method);
            if (!integration) raise(usageError("method is fourier or poisson, not " + method));
            settings.method = *integration;
            settings.green = greenNamed(y);
            const Image vectors = fromArray(normals);
            if (vectors.channels() < 3) raise(usageError("normals need three channels"));
            IntegratedHeight result;
            {
                py::gil_scoped_release release;
                result = integrateNormals(vectors, settings);
            }
            return py::make_tuple(toArray(result.heightTexels), result.integrability);
        },
        py::arg("normals"), py::arg("method") = "fourier", py::arg("y") = "gl",
        "Integrates unit normals (height, width, 3) to heights: returns (heights (height, width, "
        "1) in texels, mean zero; integrability: RMS curl / RMS slope, 0 for a map that is "
        "exactly a height field's). `meso normal2height` scales these into its file.");

    m.def(
        "mips",
        [](const Array& codes, const std::string& method, int lobes, double baseRoughness) {
            const std::optional<MipMethod> mipMethod = parseMipMethod(method);
            if (!mipMethod) raise(usageError("unknown mip method '" + method + "'"));
            if (lobes < 1 || lobes > 4) raise(usageError("lobes is 1 to 4"));
            NormalMipOptions options;
            options.method = *mipMethod;
            options.lobes = lobes;
            options.baseRoughness = baseRoughness;
            const Image map = fromArray(codes);
            NormalMipChain chain;
            {
                Result<DecodedNormals> decoded = [&] {
                    py::gil_scoped_release release;
                    return decodeNormalMap(map, std::string("normal map"));
                }();
                const DecodedNormals normals = unwrap(std::move(decoded));
                py::gil_scoped_release release;
                chain = buildNormalMips(normals, options);
            }
            py::dict textures;
            for (const MipTexture& texture : chain.textures) {
                py::list levels;
                for (const Image& level : texture.levels) levels.append(toArray(level));
                textures[py::str(texture.suffix)] = py::make_tuple(texture.layout, levels);
            }
            py::list roughness;
            for (const Image& level : chain.roughness) roughness.append(toArray(level));
            py::dict out;
            out["textures"] = textures;
            out["roughness"] = roughness;
            return out;
        },
        py::arg("codes"), py::arg("method") = "box", py::arg("lobes") = 1,
        py::arg("base_roughness") = 0.0,
        "The mip chain of a normal map's rgb codes (read_image's values) as `meso mips` builds "
        "it (box, toksvig, lean, vmf): {'textures': {suffix: (layout, [level 0, 1, ...])}, "
        "'roughness': [levels]}; suffix '' is the first texture, layouts as the command's "
        "metadata states them.");

    m.def(
        "value_mips",
        [](const Array& values, const std::string& filter, const std::string& wrap,
           std::optional<float> alphaCutoff) {
            const std::optional<MipFilter> mipFilter = parseMipFilter(filter);
            if (!mipFilter) raise(usageError("filter is box, kaiser or lanczos, not " + filter));
            if (wrap != "clamp" && wrap != "repeat")
                raise(usageError("wrap is clamp or repeat, not " + wrap));
            if (alphaCutoff && !(*alphaCutoff > 0 && *alphaCutoff < 1))
                raise(usageError("alpha_cutoff lies between 0 and 1 (both excluded)"));
            const Image image = fromArray(values);
            if (alphaCutoff && alphaChannel(image) < 0)
                raise(usageError("alpha_cutoff needs alpha: 2 channels (grey, alpha) or 4"));
            ValueMipOptions options;
            options.filter = *mipFilter;
            options.edges = wrap == "repeat" ? EdgeMode::kRepeat : EdgeMode::kClamp;
            options.alphaCutoff = alphaCutoff;
            std::vector<Image> levels;
            {
                py::gil_scoped_release release;
                levels = buildValueMips(image, options);
            }
            py::list out;
            for (const Image& level : levels) out.append(toArray(level));
            return out;
        },
        py::arg("values"), py::arg("filter") = "box", py::arg("wrap") = "clamp",
        py::arg("alpha_cutoff") = std::nullopt,
        "The mip chain of a colour or data image as `meso mips --content color|data` builds it: "
        "[level 0, 1, ...]. Values are filtered as given: pass colour in linear light (sRGB "
        "decoded) and encode it again for writing. alpha_cutoff keeps each level's alpha "
        "coverage at that cut-off.");
}

} // namespace meso::python
