#include <meso/jobs/height_to_normal_job.h>

#include <meso/jobs/option_names.h>
#include <meso/core/atomic_file.h>
#include <meso/core/progress.h>
#include <meso/io/texture/block_normal_file.h>
#include <meso/io/texture/block_texture.h>
#include <meso/io/image/image_io.h>
#include <meso/io/image/normal_map_file.h>
#include <meso/maps/height_to_normal.h>

#include <fmt/format.h>

namespace meso {

namespace {

const JobField<HeightToNormalJob> kFields[] = {
    {"input", &HeightToNormalJob::input, "height map (grey; colour is read as luminance)", true,
     true},
    {"output", &HeightToNormalJob::output, "output image", true, false, "-o"},
    {"filter", choiceField(&HeightToNormalJob::filter, derivativeFilterNames()),
     "derivative filter"},
    {"wrap", choiceField(&HeightToNormalJob::wrap, edgeWrapNames()),
     "edges: repeat (tileable) or clamp"},
    {"y", choiceField(&HeightToNormalJob::y, greenNames()),
     "green convention: gl (+Y up) or dx (+Y down)"},
    {"encoding", choiceField(&HeightToNormalJob::encoding, encodingChoices()), "output encoding"},
    {"dither", choiceField(&HeightToNormalJob::dither, ditherNames()),
     "dithering of 8-bit encodings"},
    {"format", choiceField(&HeightToNormalJob::format, withNone("auto", blockFormatChoices())),
     "block format of a .dds / .ktx2 output (auto: bc5)"},
    {"height-scale", &HeightToNormalJob::heightScale, "height of a texel value 1, in texels"},
    {"height-mesh", &HeightToNormalJob::heightMesh,
     "height of a texel value 1, in mesh units (with --texel-size; replaces --height-scale)"},
    {"texel-size", &HeightToNormalJob::texelSize, "texel size in mesh units"},
    {"derivative", &HeightToNormalJob::derivative,
     "write a derivative map (dh/ds, dh/dt; float .exr or .tif) instead"},
    {"strict", &HeightToNormalJob::strict, "refuse colour images instead of using luminance"},
};

} // namespace

JobFields<HeightToNormalJob> heightToNormalJobFields() { return kFields; }

Result<JobResult> runHeightToNormalJob(const HeightToNormalJob& job, const JobHooks& hooks) {
    if (job.input.empty() || job.output.empty())
        return usageError("height2normal needs an input and --output");
    if (job.heightScale <= 0 || job.heightMesh < 0 || job.texelSize < 0)
        return usageError("--height-scale, --height-mesh and --texel-size must be positive");
    if ((job.heightMesh > 0) != (job.texelSize > 0))
        return usageError("--height-mesh and --texel-size go together");
    const std::string inputs[] = {job.input};
    const std::string outputs[] = {job.output};
    if (Status s = checkOutputs(outputs, inputs); !s) return s.error();
    const Encoding encoding = job.derivative ? Encoding::kFloat32 : job.encoding;
    const bool blockOutput = isBlockTextureExtension(job.output);
    if (job.format && !blockOutput)
        return usageError(job.output,
                          "--format " + optionName(*job.format) + " needs a .dds or .ktx2 output");
    if (blockOutput && job.derivative)
        return usageError(job.output, "a derivative map holds signed values: write .exr or .tif");
    if (!blockOutput)
        if (Status s = checkEncodingFile(job.output, encoding); !s) return s.error();

    Result<LoadedImage> loaded = readImage(job.input);
    if (!loaded) return loaded.error();
    const Image& image = loaded->image;
    if (hasColour(image)) {
        if (job.strict)
            return inputError(job.input, "is a colour image, not a height map (--strict)");
        hooks.warn("'" + job.input + "' is a colour image; using its luminance as height");
    }
    HeightToNormalSettings settings;
    settings.filter = job.filter;
    settings.wrap = job.wrap;
    settings.green = job.y;
    settings.heightScaleTexels =
        job.heightMesh > 0 ? job.heightMesh / job.texelSize : job.heightScale;

    Progress progress("height2normal", 2, "steps");
    const Image height = heightFromImage(image);
    std::map<std::string, std::string> metadata = {
        {"height_scale_texels", fmt::format("{}", settings.heightScaleTexels)},
        {"filter", toString(settings.filter)},
        {"wrap", optionName(job.wrap)}};
    Status written;
    if (job.derivative) {
        const Image derivatives = heightToDerivatives(height, settings);
        progress.advance(1);
        metadata["content"] = "derivative map: dh/ds, dh/dt in texels per texel, t up";
        ImageWriteOptions options;
        options.bits = 32;
        options.metadata = metadata;
        written = writeImage(job.output, derivatives, options);
    } else if (blockOutput) {
        const Image normals = heightToNormals(height, settings);
        progress.advance(1);
        written = writeBlockNormalMap(job.output, normals, job.format, settings.green, metadata);
    } else {
        const Image codes = heightToEncodedNormals(height, settings, encoding, job.dither);
        progress.advance(1);
        written = writeNormalMapFile(job.output, codes, encoding, settings.green, metadata);
    }
    if (!written) return written.error();
    progress.advance(1);
    return JobResult{{job.output}, {}};
}

} // namespace meso
