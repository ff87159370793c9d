// OpenGL contexts without a window: EGL through libepoxy. The device platform
// (EGL_EXT_device_enumeration + EGL_EXT_platform_device: NVIDIA's driver on a GPU server, Mesa's
// software device) is tried first, then Mesa's surfaceless platform (EGL_MESA_platform_surfaceless:
// llvmpipe in CI). Rendering goes to framebuffer objects (render/framebuffer.h); the context
// has no default framebuffer.
#pragma once

#include <meso/core/result.h>

#include <memory>
#include <string>

namespace meso::render {

enum class GlProfile {
    kCore45,          // OpenGL 4.5 core: every GLSL technique
    kCompatibility45, // OpenGL 4.5 compatibility (or the highest the driver offers that has
                      // GL_ARB_vertex_program and GL_ARB_fragment_program): `arb-legacy`
};

// What the driver reported once the context was current.
struct GlInfo {
    std::string platform; // "EGL device", "EGL surfaceless" or "GLFW window"
    std::string vendor;
    std::string renderer;
    std::string version;
    int major = 0;
    int minor = 0;
    bool tessellation = false;    // a tessellation control shader compiles
    bool geometryShaders = false; // a geometry shader compiles
    bool arbPrograms = false;     // GL_ARB_vertex_program and GL_ARB_fragment_program
};

// A current OpenGL context on this thread until the object dies. Move-only by pointer.
class HeadlessContext {
public:
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    const GlInfo& info() const { return mInfo; }
    // Makes this context current on the calling thread again.
    void makeCurrent();

    struct Impl;

private:
    friend Result<std::unique_ptr<HeadlessContext>> createHeadlessContext(GlProfile);
    explicit HeadlessContext(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> mImpl;
    GlInfo mInfo;
};

// Creates and makes current a headless context of `profile`. Errors (ErrorKind::kMissingFeature)
// name what was found and what is needed, in one line: "OpenGL 4.5 core profile is needed;
// found OpenGL 3.3 (llvmpipe) through EGL surfaceless". With KHR_debug, driver messages of high
// severity are printed to stderr in debug builds (NDEBUG unset).
Result<std::unique_ptr<HeadlessContext>> createHeadlessContext(GlProfile profile);

// Queries the current context (any platform) into a GlInfo: version, vendor, renderer, and
// whether tessellation and geometry shaders compile. `platform` is copied into the result.
GlInfo queryCurrentContext(const std::string& platform);

// Installs the KHR_debug callback on the current context (debug builds only; no-op otherwise).
void installDebugOutput();

} // namespace meso::render
