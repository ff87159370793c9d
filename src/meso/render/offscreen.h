// Offscreen rendering, what `meso render`, the tests and the benchmarks share: a headless
// context per profile (created on first use, kept for the process), a framebuffer of the
// scene's size, N frames with GPU timer queries, and the last frame read back.
#pragma once

#include <meso/core/image.h>
#include <meso/core/result.h>
#include <meso/render/gl_context.h>
#include <meso/render/scene.h>
#include <meso/render/technique.h>

#include <vector>

namespace meso::render {

// The process's headless context of `profile`, made current. Created once; an error (no
// OpenGL 4.5) is returned again on every call.
Result<HeadlessContext*> headlessContext(GlProfile profile);

struct OffscreenResult {
    Image image;                              // linear RGB, row 0 at the top, scene width × height
    std::vector<double> frameMilliseconds;    // wall time of each frame, draw to glFinish
    std::vector<double> gpuTimerMilliseconds; // GL_TIME_ELAPSED of each frame (see below)
};

struct OffscreenOptions {
    int frames = 1;      // frames drawn (the image is the last one)
    bool timing = false; // measure each frame: wall clock around draw + glFinish, and a
                         // GL_TIME_ELAPSED query. On a GPU the two agree closely; llvmpipe
                         // rasterizes when the frame is flushed, outside the query, so there
                         // the wall time is the figure that means something.
};

// Compiles `technique` on the context of its profile, prepares it for `scene` (every map on)
// and renders `scene` with it.
Result<OffscreenResult> renderOffscreen(const LoadedScene& scene, Technique& technique,
                                        const TechniqueBlock& values,
                                        const OffscreenOptions& options = {});

} // namespace meso::render
