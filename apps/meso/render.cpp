// meso render: one offscreen frame of a scene (flags or a JSON scene file) with a technique,
// written as an sRGB PNG (or any format writeImage knows); --stats times --frames N frames with
// GPU timer queries.
#include "command.h"
#include "render_options.h"

#include <meso/core/atomic_file.h>
#include <meso/core/progress.h>
#include <meso/io/image/image_io.h>
#include <meso/render/offscreen.h>
#include <meso/render/technique_registry.h>

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace meso::cli {

namespace {

struct RenderCommandOptions {
    SceneFlags scene;
    std::string output;
    int frames = 1;
    bool stats = false;
};

int runRender(CLI::App& sub, const RenderCommandOptions& options) {
    Result<render::SceneDescription> description = buildSceneDescription(sub, options.scene);
    if (!description) return reportError(description.error());
    Result<std::unique_ptr<render::Technique>> technique =
        render::createTechnique(description->technique);
    if (!technique) return reportError(technique.error());
    {
        std::vector<std::string> warnings;
        if (Status s =
                (*technique)->checkInput(description->parameters, description->material, warnings);
            !s)
            return reportError(s.error());
        for (const std::string& w : warnings) warn(w);
    }
    Result<render::TechniqueBlock> values =
        render::techniqueValues((*technique)->info(), description->parameters);
    if (!values) return reportError(values.error());
    if (!isWritableImageExtension(options.output))
        return reportError(outputError(options.output, "not an image format meso can write"));
    const std::vector<std::string> outputs = {options.output};
    if (Status s = checkOutputs(outputs, sceneInputs(*description)); !s)
        return reportError(s.error());

    Result<render::LoadedScene> scene = render::loadScene(*description, (*technique)->info().needs);
    if (!scene) return reportError(scene.error());
    for (const std::string& w : scene->warnings) warn(w);
    Progress progress("render", uint64_t(options.frames), "frames");
    render::OffscreenOptions offscreen;
    offscreen.frames = options.frames;
    offscreen.timing = options.stats;
    Result<render::OffscreenResult> result =
        render::renderOffscreen(*scene, **technique, *values, offscreen);
    if (!result) return reportError(result.error());
    progress.advance(uint64_t(options.frames));
    progress.finish();

    ImageWriteOptions write;
    write.bits = 8;
    write.space = ColorSpace::kSrgb;
    write.metadata["technique"] = description->technique;
    if (Status s = writeImage(options.output, result->image, write); !s)
        return reportError(s.error());

    if (options.stats) {
        Result<render::HeadlessContext*> context =
            render::headlessContext((*technique)->info().profile);
        std::vector<double> ms = result->frameMilliseconds;
        std::vector<double> gpu = result->gpuTimerMilliseconds;
        std::sort(ms.begin(), ms.end());
        std::sort(gpu.begin(), gpu.end());
        const double mean = std::accumulate(ms.begin(), ms.end(), 0.0) / double(ms.size());
        const render::GlInfo& info = (*context)->info();
        std::printf("technique  %s\n", description->technique.c_str());
        std::printf("size       %d x %d, %d sample%s\n", description->width, description->height,
                    description->samples, description->samples == 1 ? "" : "s");
        std::printf("triangles  %zu\n", scene->mesh.triangleCount());
        std::printf("frame ms   mean %.3f, median %.3f, min %.3f over %zu frames (draw to "
                    "glFinish)\n",
                    mean, ms[ms.size() / 2], ms.front(), ms.size());
        std::printf("gpu timer  median %.3f ms (GL_TIME_ELAPSED)\n", gpu[gpu.size() / 2]);
        std::printf("context    %s, %s, %s\n", info.platform.c_str(), info.renderer.c_str(),
                    info.version.c_str());
        for (const std::string& line : (*technique)->report()) std::printf("%s\n", line.c_str());
    }
    return 0;
}

} // namespace

RunCommand addRenderCommand(CLI::App& parent, const GlobalOptions&) {
    auto options = std::make_shared<RenderCommandOptions>();
    CLI::App* sub = parent.add_subcommand("render", "render a mesh with its maps offscreen to an "
                                                    "image (OpenGL 4.5, EGL headless)");
    addSceneFlags(*sub, options->scene);
    sub->add_option("-o,--output", options->output, "output image (.png, .exr, .tif, ...)")
        ->required();
    sub->add_option("--frames", options->frames, "frames to draw (the image is the last)")
        ->check(CLI::Range(1, 100000));
    sub->add_flag("--stats", options->stats, "print GPU ms per frame (timer queries)");
    return [options, sub] { return runRender(*sub, *options); };
}

} // namespace meso::cli
