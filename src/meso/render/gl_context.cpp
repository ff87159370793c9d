#include <meso/render/gl_context.h>

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <fmt/format.h>

#include <cstdio>
#include <cstring>
#include <vector>

namespace meso::render {

struct HeadlessContext::Impl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    std::string platform;
};

namespace {

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const size_t length = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += length) {
        const bool startOk = p == list || p[-1] == ' ';
        const bool endOk = p[length] == ' ' || p[length] == '\0';
        if (startOk && endOk) return true;
    }
    return false;
}

// The displays to try, in order: every EGL device, then the surfaceless platform.
struct Candidate {
    EGLDisplay display;
    std::string platform;
};

std::vector<Candidate> candidateDisplays() {
    std::vector<Candidate> out;
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (hasExtension(client, "EGL_EXT_device_enumeration") &&
        hasExtension(client, "EGL_EXT_platform_device")) {
        EGLint count = 0;
        if (eglQueryDevicesEXT(0, nullptr, &count) && count > 0) {
            std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
            eglQueryDevicesEXT(count, devices.data(), &count);
            for (EGLint i = 0; i < count; ++i) {
                EGLDisplay d =
                    eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[size_t(i)], nullptr);
                if (d != EGL_NO_DISPLAY) out.push_back({d, fmt::format("EGL device {}", i)});
            }
        }
    }
    if (hasExtension(client, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay d =
            eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (d != EGL_NO_DISPLAY) out.push_back({d, "EGL surfaceless"});
    }
    return out;
}

EGLContext createOn(EGLDisplay display, GlProfile profile) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) return EGL_NO_CONTEXT;
    const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
    if (!hasExtension(extensions, "EGL_KHR_surfaceless_context") || !eglBindAPI(EGL_OPENGL_API)) {
        eglTerminate(display);
        return EGL_NO_CONTEXT;
    }
    EGLConfig config = nullptr;
    if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
        const EGLint attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLint found = 0;
        if (!eglChooseConfig(display, attributes, &config, 1, &found) || found == 0) {
            eglTerminate(display);
            return EGL_NO_CONTEXT;
        }
    }
    const bool core = profile == GlProfile::kCore45;
    std::vector<EGLint> attributes = {EGL_CONTEXT_MAJOR_VERSION,
                                      4,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      5,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      core ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT
                                           : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT};
#ifndef NDEBUG
    attributes.insert(attributes.end(), {EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE});
#endif
    attributes.push_back(EGL_NONE);
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes.data());
    if (context == EGL_NO_CONTEXT && !core) {
        // Some drivers offer compatibility contexts only below 4.5: take what they have.
        const EGLint fallback[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                   EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
        context = eglCreateContext(display, config, EGL_NO_CONTEXT, fallback);
    }
    if (context == EGL_NO_CONTEXT) return EGL_NO_CONTEXT;
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        eglDestroyContext(display, context);
        return EGL_NO_CONTEXT;
    }
    return context;
}

bool compiles(GLenum stage, const char* source) {
    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    glDeleteShader(shader);
    return ok == GL_TRUE;
}

#ifndef NDEBUG
void GLAPIENTRY debugMessage(GLenum, GLenum type, GLuint, GLenum severity, GLsizei,
                             const GLchar* message, const void*) {
    if (severity == GL_DEBUG_SEVERITY_HIGH || type == GL_DEBUG_TYPE_ERROR)
        std::fprintf(stderr, "gl: %s\n", message);
}
#endif

} // namespace

void installDebugOutput() {
#ifndef NDEBUG
    if (epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_KHR_debug")) {
        glEnable(GL_DEBUG_OUTPUT);
        glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        glDebugMessageCallback(debugMessage, nullptr);
    }
#endif
}

GlInfo queryCurrentContext(const std::string& platform) {
    GlInfo info;
    info.platform = platform;
    auto text = [](GLenum name) {
        const GLubyte* s = glGetString(name);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("unknown");
    };
    info.vendor = text(GL_VENDOR);
    info.renderer = text(GL_RENDERER);
    info.version = text(GL_VERSION);
    const int version = epoxy_gl_version();
    info.major = version / 10;
    info.minor = version % 10;
    if (version >= 40) {
        info.tessellation = compiles(GL_TESS_CONTROL_SHADER,
                                     "#version 400\nlayout(vertices = 3) out;\nvoid main() {\n"
                                     "gl_TessLevelOuter[0] = 1.0;\n}\n");
        info.geometryShaders =
            compiles(GL_GEOMETRY_SHADER, "#version 400\nlayout(triangles) in;\n"
                                         "layout(triangle_strip, max_vertices = 3) out;\n"
                                         "void main() { EmitVertex(); }\n");
    }
    info.arbPrograms = epoxy_has_gl_extension("GL_ARB_vertex_program") &&
                       epoxy_has_gl_extension("GL_ARB_fragment_program");
    return info;
}

HeadlessContext::HeadlessContext(std::unique_ptr<Impl> impl) : mImpl(std::move(impl)) {}

HeadlessContext::~HeadlessContext() {
    if (mImpl->display != EGL_NO_DISPLAY) {
        eglMakeCurrent(mImpl->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (mImpl->context != EGL_NO_CONTEXT) eglDestroyContext(mImpl->display, mImpl->context);
        eglTerminate(mImpl->display);
    }
}

void HeadlessContext::makeCurrent() {
    eglMakeCurrent(mImpl->display, EGL_NO_SURFACE, EGL_NO_SURFACE, mImpl->context);
}

Result<std::unique_ptr<HeadlessContext>> createHeadlessContext(GlProfile profile) {
    const bool core = profile == GlProfile::kCore45;
    const std::string needed = core ? "OpenGL 4.5 core profile"
                                    : "an OpenGL compatibility profile with "
                                      "GL_ARB_vertex_program and GL_ARB_fragment_program";
    std::string found;
    for (const Candidate& candidate : candidateDisplays()) {
        EGLContext context = createOn(candidate.display, profile);
        if (context == EGL_NO_CONTEXT) {
            if (found.empty()) found = "no usable context through " + candidate.platform;
            continue;
        }
        GlInfo info = queryCurrentContext(candidate.platform);
        const bool versionOk = info.major > 4 || (info.major == 4 && info.minor >= 5);
        const bool ok =
            core ? versionOk && info.tessellation && info.geometryShaders : info.arbPrograms;
        if (!ok) {
            found =
                fmt::format("OpenGL {}.{} ({}){} through {}", info.major, info.minor, info.renderer,
                            core && versionOk ? " without tessellation or geometry shaders" : "",
                            candidate.platform);
            eglMakeCurrent(candidate.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            eglDestroyContext(candidate.display, context);
            eglTerminate(candidate.display);
            continue;
        }
        auto impl = std::make_unique<HeadlessContext::Impl>();
        impl->display = candidate.display;
        impl->context = context;
        impl->platform = candidate.platform;
        std::unique_ptr<HeadlessContext> result(new HeadlessContext(std::move(impl)));
        result->mInfo = std::move(info);
        installDebugOutput();
        return result;
    }
    if (found.empty()) found = "no EGL device or surfaceless platform";
    Error error;
    error.problem = needed + " is needed; found " + found;
    error.kind = ErrorKind::kMissingFeature;
    return error;
}

} // namespace meso::render
