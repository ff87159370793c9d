#include <meso/render/offscreen.h>

#include <meso/render/framebuffer.h>
#include <meso/render/scene_renderer.h>

#include <epoxy/gl.h>

#include <chrono>
#include <memory>

namespace meso::render {

Result<HeadlessContext*> headlessContext(GlProfile profile) {
    static std::optional<Result<std::unique_ptr<HeadlessContext>>> contexts[2];
    auto& slot = contexts[profile == GlProfile::kCore45 ? 0 : 1];
    if (!slot) slot.emplace(createHeadlessContext(profile));
    if (!slot->ok()) return slot->error();
    HeadlessContext* context = slot->value().get();
    context->makeCurrent();
    return context;
}

Result<OffscreenResult> renderOffscreen(const LoadedScene& scene, Technique& technique,
                                        const TechniqueBlock& values,
                                        const OffscreenOptions& options) {
    Result<HeadlessContext*> context = headlessContext(technique.info().profile);
    if (!context) return context.error();
    MESO_TRY(technique.compile());
    MESO_TRY(technique.prepare(techniqueScene(scene)));
    const SceneDescription& d = scene.description;
    OffscreenResult result;
    {
        Framebuffer target(d.width, d.height, d.samples);
        SceneRenderer renderer(scene);
        const FrameSettings settings = initialFrameSettings(scene);
        GpuTimer timer;
        for (int frame = 0; frame < std::max(options.frames, 1); ++frame) {
            target.bindForDrawing();
            if (!options.timing) {
                renderer.draw(technique, settings, values, 0, 0, d.width, d.height);
                continue;
            }
            glFinish();
            const auto start = std::chrono::steady_clock::now();
            timer.begin();
            renderer.draw(technique, settings, values, 0, 0, d.width, d.height);
            timer.end();
            glFinish();
            const auto stop = std::chrono::steady_clock::now();
            result.frameMilliseconds.push_back(
                std::chrono::duration<double, std::milli>(stop - start).count());
            result.gpuTimerMilliseconds.push_back(timer.milliseconds());
        }
        result.image = target.readColor();
    }
    glFinish();
    return result;
}

} // namespace meso::render
