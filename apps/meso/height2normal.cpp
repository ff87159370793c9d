// meso height2normal IN -o OUT: tangent-space normal map (or derivative map) from a height map.
#include "command.h"

#include <meso/core/atomic_file.h>
#include <meso/core/progress.h>
#include <meso/io/block_texture.h>
#include <meso/io/image_io.h>
#include <meso/maps/block_normal_file.h>
#include <meso/maps/height_to_normal.h>
#include <meso/maps/map_file.h>

#include <fmt/format.h>

#include <cstdio>

namespace meso::cli {

namespace {

struct Height2NormalOptions {
    std::string input, output;
    std::string filter = "central";
    std::string wrap = "repeat";
    std::string green = "gl";
    std::string encoding = "rgb8";
    std::string dither = "none";
    std::string format = "auto";
    double heightScaleTexels = 4.0;
    double heightMeshUnits = 0, texelSizeMeshUnits = 0;
    bool derivative = false;
    bool strict = false;
};

int runHeight2Normal(const Height2NormalOptions& o) {
    const std::string inputs[] = {o.input};
    const std::string outputs[] = {o.output};
    if (Status s = checkOutputs(outputs, inputs); !s) return reportError(s.error());
    const Encoding encoding = o.derivative ? Encoding::kFloat32 : *parseEncoding(o.encoding);
    const bool blockOutput = isBlockTextureExtension(o.output);
    if (o.format != "auto" && !blockOutput)
        return reportError({o.output,
                            {},
                            "--format " + o.format + " needs a .dds or .ktx2 output",
                            ExitCode::kUsage});
    if (blockOutput && o.derivative)
        return reportError({o.output,
                            {},
                            "a derivative map holds signed values: write .exr or .tif",
                            ExitCode::kUsage});
    if (!blockOutput)
        if (Status s = checkEncodingFile(o.output, encoding); !s) return reportError(s.error());
    if ((o.heightMeshUnits > 0) != (o.texelSizeMeshUnits > 0))
        return reportError(
            {{}, {}, "--height-mesh and --texel-size go together", ExitCode::kUsage});

    Result<LoadedImage> loaded = readImage(o.input);
    if (!loaded) return reportError(loaded.error());
    const Image& image = loaded->image;
    if (hasColour(image)) {
        if (o.strict)
            return reportError(
                inputError(o.input, "is a colour image, not a height map (--strict)"));
        warn("'" + o.input + "' is a colour image; using its luminance as height");
    }
    HeightToNormalSettings settings;
    settings.filter = *parseDerivativeFilter(o.filter);
    settings.wrap = o.wrap == "clamp" ? EdgeWrap::kClamp : EdgeWrap::kRepeat;
    settings.green = *parseGreen(o.green);
    settings.heightScaleTexels =
        o.heightMeshUnits > 0 ? o.heightMeshUnits / o.texelSizeMeshUnits : o.heightScaleTexels;

    Progress progress("height2normal", 2, "steps");
    const Image height = heightFromImage(image);
    std::map<std::string, std::string> metadata = {
        {"height_scale_texels", fmt::format("{}", settings.heightScaleTexels)},
        {"filter", toString(settings.filter)},
        {"wrap", o.wrap}};
    Status written;
    if (o.derivative) {
        const Image derivatives = heightToDerivatives(height, settings);
        progress.advance(1);
        metadata["content"] = "derivative map: dh/ds, dh/dt in texels per texel, t up";
        ImageWriteOptions options;
        options.bits = 32;
        options.metadata = metadata;
        written = writeImage(o.output, derivatives, options);
    } else if (blockOutput) {
        const Image normals = heightToNormals(height, settings);
        progress.advance(1);
        written = writeBlockNormalMap(
            o.output, normals, o.format == "auto" ? std::nullopt : parseBlockFormat(o.format),
            settings.green, metadata);
    } else {
        const Image codes =
            heightToEncodedNormals(height, settings, encoding, *parseDither(o.dither));
        progress.advance(1);
        written = writeNormalMapFile(o.output, codes, encoding, settings.green, metadata);
    }
    if (!written) return reportError(written.error());
    progress.advance(1);
    return 0;
}

} // namespace

RunCommand addHeight2NormalCommand(CLI::App& parent, const GlobalOptions&) {
    auto o = std::make_shared<Height2NormalOptions>();
    CLI::App* sub = parent.add_subcommand(
        "height2normal", "tangent-space normal map (or derivative map) from a height map");
    sub->add_option("input", o->input, "height map (grey; colour is read as luminance)")
        ->required();
    sub->add_option("-o,--output", o->output, "output image")->required();
    addChoice(*sub, "--filter", o->filter, {"central", "sobel", "scharr"}, "derivative filter");
    addChoice(*sub, "--wrap", o->wrap, {"repeat", "clamp"}, "edges: repeat (tileable) or clamp");
    addChoice(*sub, "--y", o->green, {"gl", "dx"}, "green convention: gl (+Y up) or dx (+Y down)");
    addChoice(*sub, "--encoding", o->encoding, encodingNames(), "output encoding");
    addChoice(*sub, "--dither", o->dither, {"none", "ordered", "blue-noise"},
              "dithering of 8-bit encodings");
    std::vector<std::string> formats = blockFormatNames();
    formats.insert(formats.begin(), "auto");
    addChoice(*sub, "--format", o->format, formats,
              "block format of a .dds / .ktx2 output (auto: bc5)");
    auto* scale = sub->add_option("--height-scale", o->heightScaleTexels,
                                  "height of a texel value 1, in texels")
                      ->capture_default_str()
                      ->check(CLI::PositiveNumber);
    auto* mesh = sub->add_option("--height-mesh", o->heightMeshUnits,
                                 "height of a texel value 1, in mesh units (with --texel-size)")
                     ->check(CLI::PositiveNumber);
    sub->add_option("--texel-size", o->texelSizeMeshUnits, "texel size in mesh units")
        ->check(CLI::PositiveNumber);
    scale->excludes(mesh);
    sub->add_flag("--derivative", o->derivative,
                  "write a derivative map (dh/ds, dh/dt; float .exr or .tif) instead");
    sub->add_flag("--strict", o->strict, "refuse colour images instead of using luminance");
    return [o] { return runHeight2Normal(*o); };
}

} // namespace meso::cli
