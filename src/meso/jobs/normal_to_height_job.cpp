#include <meso/jobs/normal_to_height_job.h>

#include <meso/jobs/option_names.h>
#include <meso/core/atomic_file.h>
#include <meso/core/progress.h>
#include <meso/core/text.h>
#include <meso/io/image/image_io.h>
#include <meso/io/image/normal_map_file.h>
#include <meso/maps/normal_to_height.h>

#include <fmt/format.h>

#include <algorithm>

namespace meso {

namespace {

const JobField<NormalToHeightJob> kFields[] = {
    {"input", &NormalToHeightJob::input, "tangent-space normal map", true, true},
    {"output", &NormalToHeightJob::output, "height map (16-bit, or float for .exr)", true, false,
     "-o"},
    {"method", choiceField(&NormalToHeightJob::method, integrationNames()),
     "fourier: tileable maps (periodic); poisson: non-tileable (Neumann edges)"},
    {"y", choiceField(&NormalToHeightJob::y, withNone("auto", greenNames())),
     "green convention of the input (auto: metadata, else guessed)"},
    {"encoding", choiceField(&NormalToHeightJob::encoding, withNone("auto", encodingChoices())),
     "encoding of the input"},
    {"height-scale", &NormalToHeightJob::heightScale,
     "texels per output value 1 (default 0: fit the range to [0, 1])"},
    {"force", &NormalToHeightJob::force, "integrate maps that do not look tangent-space"},
};

} // namespace

JobFields<NormalToHeightJob> normalToHeightJobFields() { return kFields; }

Result<JobResult> runNormalToHeightJob(const NormalToHeightJob& job, const JobHooks& hooks) {
    if (job.input.empty() || job.output.empty())
        return usageError("normal2height needs an input and --output");
    if (job.heightScale < 0) return usageError("--height-scale must be positive");
    const std::string inputs[] = {job.input};
    const std::string outputs[] = {job.output};
    if (Status s = checkOutputs(outputs, inputs); !s) return s.error();
    if (!isWritableImageExtension(job.output))
        return outputError(job.output, "unknown image extension");
    Result<NormalMapFile> file = readNormalMapFile(job.input, job.encoding);
    if (!file) return file.error();
    if (file->guess.kind != NormalMapKind::kTangentSpace && !job.force)
        return inputError(job.input, std::string("looks like ") + toString(file->guess.kind) +
                                         ", not a tangent-space normal map (--force to "
                                         "integrate it anyway)");
    NormalToHeightSettings settings;
    settings.method = job.method;
    if (job.y) {
        settings.green = *job.y;
    } else if (file->green != GreenConvention::kUnknown) {
        settings.green = file->green;
        if (!file->greenStated)
            hooks.warn(fmt::format("'{}': green convention guessed as {} (confidence {:.2f}); "
                                   "set --y to override",
                                   job.input, toString(file->green), file->guess.greenConfidence));
    } else {
        hooks.warn("'" + job.input + "': green convention unknown, assuming gl (set --y)");
    }

    Progress progress("normal2height", 2, "steps");
    IntegratedHeight result = integrateNormals(file->normals, settings);
    progress.advance(1);
    Image& h = result.heightTexels;
    const auto [lo, hi] = std::minmax_element(h.values().begin(), h.values().end());
    const double low = *lo, range = double(*hi) - double(*lo);
    const double scale = job.heightScale > 0 ? job.heightScale : std::max(range, 1e-9);
    for (float& v : h.values()) v = float((double(v) - low) / scale);
    if (range > scale * (1 + 1e-6))
        hooks.warn(fmt::format("heights span {:.4g} texels, more than --height-scale {:.4g}: "
                               "values above 1 are clipped in integer files",
                               range, scale));
    ImageWriteOptions options;
    const std::string ext = lowerExtension(job.output);
    options.bits = ext == ".exr" || ext == ".hdr" ? 32 : 16;
    options.metadata = {{"height_scale_texels", fmt::format("{}", scale)},
                        {"integration", toString(settings.method)},
                        {"green", toString(settings.green)}};
    if (Status s = writeImage(job.output, h, options); !s) return s.error();
    progress.advance(1);
    progress.finish();
    return JobResult{{job.output},
                     fmt::format("height range {:.6g} texels, written with --height-scale {:.6g}; "
                                 "integrability residual {:.4g} (RMS curl {:.4g} / RMS slope "
                                 "{:.4g}), fit residual {:.4g} texels",
                                 range, scale, result.integrability, result.curlRms,
                                 result.gradientRms, result.fitResidualRms)};
}

} // namespace meso
