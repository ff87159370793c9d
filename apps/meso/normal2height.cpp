// meso normal2height IN -o OUT: integrate a tangent-space normal map back to a height map.
#include "command.h"

#include <meso/core/atomic_file.h>
#include <meso/core/progress.h>
#include <meso/io/image_io.h>
#include <meso/maps/map_file.h>
#include <meso/maps/normal_to_height.h>

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace meso::cli {

namespace {

struct Normal2HeightOptions {
    std::string input, output;
    std::string method = "fourier";
    std::string green = "auto";
    std::string encoding = "auto";
    double heightScaleTexels = 0; // 0: normalize to [0, 1]
    bool force = false;
};

int runNormal2Height(const Normal2HeightOptions& o) {
    const std::string inputs[] = {o.input};
    const std::string outputs[] = {o.output};
    if (Status s = checkOutputs(outputs, inputs); !s) return reportError(s.error());
    if (!isWritableImageExtension(o.output))
        return reportError(outputError(o.output, "unknown image extension"));
    Result<NormalMapFile> file =
        readNormalMapFile(o.input, o.encoding == "auto" ? std::nullopt : parseEncoding(o.encoding));
    if (!file) return reportError(file.error());
    if (file->guess.kind != NormalMapKind::kTangentSpace && !o.force)
        return reportError(inputError(o.input, std::string("looks like ") +
                                                   toString(file->guess.kind) +
                                                   ", not a tangent-space normal map "
                                                   "(--force to integrate it anyway)"));
    NormalToHeightSettings settings;
    settings.method = *parseIntegration(o.method);
    if (o.green != "auto") {
        settings.green = *parseGreen(o.green);
    } else if (file->green != GreenConvention::kUnknown) {
        settings.green = file->green;
        if (!file->greenStated)
            warn(fmt::format("'{}': green convention guessed as {} (confidence {:.2f}); set --y "
                             "to override",
                             o.input, toString(file->green), file->guess.greenConfidence));
    } else {
        warn("'" + o.input + "': green convention unknown, assuming gl (set --y)");
    }

    Progress progress("normal2height", 2, "steps");
    IntegratedHeight result = integrateNormals(file->normals, settings);
    progress.advance(1);
    Image& h = result.heightTexels;
    const auto [lo, hi] = std::minmax_element(h.values().begin(), h.values().end());
    const double low = *lo, range = double(*hi) - double(*lo);
    const double scale = o.heightScaleTexels > 0 ? o.heightScaleTexels : std::max(range, 1e-9);
    for (float& v : h.values()) v = float((double(v) - low) / scale);
    if (range > scale * (1 + 1e-6))
        warn(fmt::format("heights span {:.4g} texels, more than --height-scale {:.4g}: values "
                         "above 1 are clipped in integer files",
                         range, scale));
    ImageWriteOptions options;
    const std::string ext = std::filesystem::path(o.output).extension().string();
    options.bits = ext == ".exr" || ext == ".EXR" || ext == ".hdr" ? 32 : 16;
    options.metadata = {{"height_scale_texels", fmt::format("{}", scale)},
                        {"integration", toString(settings.method)},
                        {"green", toString(settings.green)}};
    if (Status s = writeImage(o.output, h, options); !s) return reportError(s.error());
    progress.advance(1);
    progress.finish();
    std::printf("height range %.6g texels, written with --height-scale %.6g; integrability "
                "residual %.4g (RMS curl %.4g / RMS slope %.4g), fit residual %.4g texels\n",
                range, scale, result.integrability, result.curlRms, result.gradientRms,
                result.fitResidualRms);
    return 0;
}

} // namespace

RunCommand addNormal2HeightCommand(CLI::App& parent, const GlobalOptions&) {
    auto o = std::make_shared<Normal2HeightOptions>();
    CLI::App* sub = parent.add_subcommand("normal2height",
                                          "integrate a tangent-space normal map to a height map");
    sub->add_option("input", o->input, "tangent-space normal map")->required();
    sub->add_option("-o,--output", o->output, "height map (16-bit, or float for .exr)")->required();
    addChoice(*sub, "--method", o->method, {"fourier", "poisson"},
              "fourier: tileable maps (periodic); poisson: non-tileable (Neumann edges)");
    addChoice(*sub, "--y", o->green, {"auto", "gl", "dx"},
              "green convention of the input (auto: metadata, else guessed)");
    std::vector<std::string> encodings = encodingNames();
    encodings.insert(encodings.begin(), "auto");
    addChoice(*sub, "--encoding", o->encoding, encodings, "encoding of the input");
    sub->add_option("--height-scale", o->heightScaleTexels,
                    "texels per output value 1 (default: fit the range to [0, 1])")
        ->check(CLI::PositiveNumber);
    sub->add_flag("--force", o->force, "integrate maps that do not look tangent-space");
    return [o] { return runNormal2Height(*o); };
}

} // namespace meso::cli
