// meso view: the scene in a window (GLFW, OpenGL 4.5) with a Dear ImGui panel: technique and
// its parameters, a split-screen comparison of two techniques, light, camera, material, map
// switches, frame time, and a screenshot key. Left drag orbits, the wheel zooms.
// `--screenshot FILE --frames N` renders N frames, writes the last one (without the panel) and
// exits, so scripts and tests can drive it; `--report-fps` prints the frame rate it held.
//
// The Viewer class: init (window, context, panel, the first techniques), frame (one frame:
// input, draw, present, panel, screenshot), shutdown (its destructor). GLFW, the window and
// ImGui are each owned by an RAII member, released in reverse order on every exit.
#include "command.h"
#include "render_options.h"

#include <meso/core/atomic_file.h>
#include <meso/io/image/image_io.h>
#include <meso/render/framebuffer.h>
#include <meso/render/gl_context.h>
#include <meso/render/gl_program.h>
#include <meso/render/scene_renderer.h>
#include <meso/render/technique_registry.h>

#include <epoxy/gl.h>

#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>

namespace meso::cli {

namespace {

struct ViewOptions {
    SceneFlags scene;
    std::string compare; // second technique for the split view
    std::string screenshot;
    int frames = 0; // 0: run until closed
    bool reportFps = false;
};

Error missingFeature(std::string problem) {
    Error e;
    e.kind = ErrorKind::kMissingFeature;
    e.problem = std::move(problem);
    return e;
}

// glfwInit for the object's life, glfwTerminate when it ends.
class GlfwLibrary {
public:
    GlfwLibrary() : mReady(glfwInit() == GLFW_TRUE) {}
    ~GlfwLibrary() {
        if (mReady) glfwTerminate();
    }
    GlfwLibrary(const GlfwLibrary&) = delete;
    GlfwLibrary& operator=(const GlfwLibrary&) = delete;
    bool ready() const { return mReady; }

private:
    bool mReady;
};

struct WindowDeleter {
    void operator()(GLFWwindow* window) const { glfwDestroyWindow(window); }
};
using WindowHandle = std::unique_ptr<GLFWwindow, WindowDeleter>;

// A Dear ImGui context with its GLFW and OpenGL 3 backends, shut down in reverse order.
class ImGuiSession {
public:
    explicit ImGuiSession(GLFWwindow* window) {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;
        ImGui_ImplGlfw_InitForOpenGL(window, true);
        ImGui_ImplOpenGL3_Init("#version 450");
    }
    ~ImGuiSession() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    ImGuiSession(const ImGuiSession&) = delete;
    ImGuiSession& operator=(const ImGuiSession&) = delete;
};

// A vertex array with no attributes, for the present pass's full-screen triangle.
class EmptyVertexArray {
public:
    EmptyVertexArray() { glCreateVertexArrays(1, &mId); }
    ~EmptyVertexArray() { glDeleteVertexArrays(1, &mId); }
    EmptyVertexArray(const EmptyVertexArray&) = delete;
    EmptyVertexArray& operator=(const EmptyVertexArray&) = delete;
    void bind() const { glBindVertexArray(mId); }

private:
    GLuint mId = 0;
};

// A technique compiled on the window's context and prepared for the scene with the maps
// switched on as `preparedMaps` says, with its parameter values.
struct ViewTechnique {
    std::unique_ptr<render::Technique> technique;
    render::TechniqueBlock values{};
    std::string error; // why it cannot run here (shown in the panel)
    ErrorKind errorCode = ErrorKind::kInput;
    bool compiled = false;
    std::optional<unsigned> preparedMaps; // bit s: map slot s was on when prepared
};

unsigned mapBits(const render::FrameSettings& settings) {
    unsigned bits = 0;
    for (int s = 0; s < render::kMapSlotCount; ++s)
        if (settings.mapEnabled[s]) bits |= 1u << s;
    return bits;
}

class Viewer {
public:
    // Opens the window and its context, builds the present pass and compiles and prepares
    // `techniques` (the first is shown, a second is the split view's right side). Errors: no
    // display or OpenGL 4.5 (kMissingFeature), a technique that cannot run on this scene.
    static Result<std::unique_ptr<Viewer>> init(render::LoadedScene scene,
                                                const ViewOptions& options,
                                                const std::vector<std::string>& techniques,
                                                bool compatibility);
    ~Viewer(); // shutdown: every GL object, then ImGui, the window and GLFW

    bool open() const { return !glfwWindowShouldClose(mWindow.get()); }
    // One frame. Returns false after the last frame --frames asked for.
    Result<bool> frame();
    void reportFps() const;

private:
    Viewer(render::LoadedScene scene, const ViewOptions& options)
        : mScene(std::move(scene)), mOptions(options) {}
    ViewTechnique& get(const std::string& name);
    void handleInput();
    void drawPanel();

    render::LoadedScene mScene;
    const ViewOptions& mOptions;
    // Released in reverse order: GL objects, ImGui, the window, GLFW.
    GlfwLibrary mGlfw;
    WindowHandle mWindow;
    render::GlInfo mInfo;
    std::optional<ImGuiSession> mImGui;
    std::optional<render::SceneRenderer> mRenderer;
    std::optional<render::GlProgram> mPresent;
    std::optional<EmptyVertexArray> mEmptyVertexArray;
    std::unique_ptr<render::Framebuffer> mTargets[2];
    std::map<std::string, ViewTechnique> mTechniques;

    render::FrameSettings mSettings;
    std::vector<std::string> mNames;
    std::string mLeft, mRight;
    bool mSplit = false;
    float mSplitAt = 0.5f;
    bool mCompatibility = false;
    std::map<std::string, float> mParameters;
    GLint mSplitLocation = -1;
    double mFrameMs = 0; // smoothed
    int mScreenshotCount = 0;
    std::string mMessage;
    double mLastX = 0, mLastY = 0;
    bool mDragging = false, mKeyWasDown = false;
    int mFrame = 0;
    std::vector<double> mFrameTimes;
    std::chrono::steady_clock::time_point mPrevious = std::chrono::steady_clock::now();
};

ViewTechnique& Viewer::get(const std::string& name) {
    ViewTechnique& v = mTechniques[name];
    if (!v.technique) {
        Result<std::unique_ptr<render::Technique>> created = render::createTechnique(name);
        v.technique = std::move(*created);
        const render::TechniqueInfo& info = v.technique->info();
        v.values = *render::techniqueValues(info, {});
        for (const auto& [key, value] : mParameters)
            if (const int slot = render::parameterSlot(info, key); slot >= 0)
                render::parameterValue(v.values, slot) = value;
        if (info.profile == render::GlProfile::kCompatibility45 && !mCompatibility)
            v.error = "needs a compatibility-profile window (start with --technique " + name + ")";
        else if (info.needs.uvs && !mScene.mesh.hasUvs())
            v.error = "needs UVs";
        else if (Status s = v.technique->compile(); !s)
            v.error = s.error().message(), v.errorCode = s.error().kind;
        v.compiled = v.error.empty();
    }
    // Prepared again whenever the panel switches a map on or off.
    const unsigned maps = mapBits(mSettings);
    if (v.compiled && v.preparedMaps != maps) {
        v.preparedMaps = maps;
        const Status s = v.technique->prepare(render::techniqueScene(mScene, mSettings.mapEnabled));
        v.error = s ? std::string() : s.error().message();
        if (!s) v.errorCode = s.error().kind;
    }
    return v;
}

void Viewer::drawPanel() {
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("meso view");
    ImGui::Text("%.2f ms/frame (%.1f fps)", mFrameMs, mFrameMs > 0 ? 1000.0 / mFrameMs : 0.0);
    auto combo = [this](const char* label, std::string& current) {
        if (ImGui::BeginCombo(label, current.c_str())) {
            for (const std::string& n : mNames)
                if (ImGui::Selectable(n.c_str(), n == current)) current = n;
            ImGui::EndCombo();
        }
    };
    combo("technique", mLeft);
    ImGui::Checkbox("split-screen", &mSplit);
    if (mSplit) {
        combo("right", mRight);
        ImGui::SliderFloat("split", &mSplitAt, 0.05f, 0.95f);
    }
    for (const std::string* name : {&mLeft, &mRight}) {
        if (name == &mRight && !mSplit) continue;
        ViewTechnique& t = get(*name);
        if (!t.error.empty())
            ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s: %s", name->c_str(), t.error.c_str());
        for (const std::string& line : t.technique->report())
            ImGui::TextWrapped("%s", line.c_str());
        const std::vector<render::TechniqueParameter>& parameters = t.technique->info().parameters;
        for (size_t slot = 0; slot < parameters.size(); ++slot) {
            const render::TechniqueParameter& p = parameters[slot];
            ImGui::SliderFloat(fmt::format("{} ({})", p.name, *name).c_str(),
                               &render::parameterValue(t.values, int(slot)), p.minValue,
                               p.maxValue);
        }
    }
    if (ImGui::CollapsingHeader("camera", ImGuiTreeNodeFlags_DefaultOpen)) {
        render::Camera& c = mSettings.camera;
        if (c.lookAt) ImGui::TextUnformatted("look-at camera (drag to switch to orbit)");
        ImGui::SliderFloat("yaw", &c.yawDegrees, -180, 180);
        ImGui::SliderFloat("pitch", &c.pitchDegrees, -89, 89);
        ImGui::SliderFloat("distance", &c.distance, 0.01f * mScene.radius, 20 * mScene.radius,
                           "%.3f", ImGuiSliderFlags_Logarithmic);
        ImGui::SliderFloat("fov", &c.fovYDegrees, 5, 120);
    }
    if (ImGui::CollapsingHeader("light", ImGuiTreeNodeFlags_DefaultOpen)) {
        render::PointLight& l = mSettings.light;
        const float r = 4 * mScene.radius;
        ImGui::SliderFloat3("position", &l.positionWorld.x, -r, r);
        ImGui::ColorEdit3("colour", &l.color.x);
        ImGui::SliderFloat("intensity", &l.intensity, 0, 10);
        ImGui::InputFloat3("attenuation", &l.attenuation.x);
    }
    if (ImGui::CollapsingHeader("material", ImGuiTreeNodeFlags_DefaultOpen)) {
        render::Material& m = mSettings.material;
        ImGui::ColorEdit3("albedo", &m.albedo.x);
        ImGui::ColorEdit3("specular", &m.specular.x);
        ImGui::SliderFloat("ambient", &m.ambient, 0, 1);
        ImGui::SliderFloat("shininess", &m.shininess, 1, 512, "%.1f", ImGuiSliderFlags_Logarithmic);
        ImGui::SliderFloat("height scale", &m.heightScale, 0, 0.5f);
        ImGui::Checkbox("Phong lobe (R.V)", &m.phongSpecular);
    }
    if (ImGui::CollapsingHeader("maps", ImGuiTreeNodeFlags_DefaultOpen))
        for (int s = 0; s < render::kMapSlotCount; ++s) {
            const bool present = mScene.maps[s].has_value();
            ImGui::BeginDisabled(!present);
            ImGui::Checkbox(fmt::format("{} map{}", render::mapSlotName(render::MapSlot(s)),
                                        present ? "" : " (none)")
                                .c_str(),
                            &mSettings.mapEnabled[s]);
            ImGui::EndDisabled();
        }
    ImGui::TextUnformatted("drag: orbit, wheel: zoom, S: screenshot");
    if (!mMessage.empty()) ImGui::TextUnformatted(mMessage.c_str());
    ImGui::End();
}

// The window's back buffer (already sRGB-encoded by the present pass) as an image.
Image readBackBuffer(int width, int height) {
    std::vector<uint8_t> rgba(size_t(width) * size_t(height) * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    Image image(width, height, 3);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c)
                image.at(x, y, c) = dequantizeUnorm8(
                    rgba[(size_t(height - 1 - y) * size_t(width) + size_t(x)) * 4 + size_t(c)]);
    return image;
}

Status writeScreenshot(const std::string& path, const Image& image) {
    ImageWriteOptions o;
    o.bits = 8;
    o.space = ColorSpace::kLinear; // the codes are already sRGB
    o.metadata["source"] = "meso view";
    return writeImage(path, image, o);
}

Result<std::unique_ptr<Viewer>> Viewer::init(render::LoadedScene scene, const ViewOptions& options,
                                             const std::vector<std::string>& techniques,
                                             bool compatibility) {
    std::unique_ptr<Viewer> v(new Viewer(std::move(scene), options));
    if (!v->mGlfw.ready())
        return missingFeature("meso view needs a window system (no display found; for headless "
                              "use meso render, or run under xvfb-run)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE,
                   compatibility ? GLFW_OPENGL_COMPAT_PROFILE : GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_RESIZABLE, options.screenshot.empty() ? GLFW_TRUE : GLFW_FALSE);
    v->mWindow.reset(glfwCreateWindow(v->mScene.description.width, v->mScene.description.height,
                                      "meso view", nullptr, nullptr));
    if (!v->mWindow)
        return missingFeature(fmt::format("meso view needs an OpenGL 4.5 {} profile window, "
                                          "which the display does not offer",
                                          compatibility ? "compatibility" : "core"));
    glfwMakeContextCurrent(v->mWindow.get());
    glfwSwapInterval(0);
    render::installDebugOutput();
    v->mInfo = render::queryCurrentContext("GLFW window");
    if (v->mInfo.major * 10 + v->mInfo.minor < 45)
        return missingFeature(
            fmt::format("OpenGL 4.5 is needed; found OpenGL {}.{} ({}) in a GLFW window",
                        v->mInfo.major, v->mInfo.minor, v->mInfo.renderer));
    v->mCompatibility = compatibility;
    v->mNames = render::techniqueNames();
    v->mLeft = techniques.front();
    v->mRight = techniques.size() > 1 ? techniques[1] : "phong";
    v->mSplit = techniques.size() > 1;
    v->mParameters = v->mScene.description.parameters;
    v->mSettings = render::initialFrameSettings(v->mScene);
    v->mRenderer.emplace(v->mScene);
    for (const std::string& name : techniques)
        if (ViewTechnique& t = v->get(name); !t.error.empty()) {
            Error e = inputError("", fmt::format("technique '{}': {}", name, t.error));
            e.kind = t.errorCode; // a missing extension stays exit code 5
            return e;
        }
    Result<render::GlProgram> present =
        render::buildProgram({"present/present.vert", "present/present.frag"});
    if (!present) return present.error();
    v->mPresent.emplace(std::move(*present));
    v->mSplitLocation = glGetUniformLocation(v->mPresent->id(), "uSplit");
    v->mEmptyVertexArray.emplace();
    v->mImGui.emplace(v->mWindow.get());
    return v;
}

Viewer::~Viewer() {
    if (!mWindow) return;
    // GL objects go while their context is current, before the window that owns it.
    mTechniques.clear();
    for (auto& t : mTargets) t.reset();
    mEmptyVertexArray.reset();
    mPresent.reset();
    mRenderer.reset();
    mImGui.reset();
}

void Viewer::handleInput() {
    // Mouse: orbit and zoom unless the panel has the mouse.
    if (ImGui::GetIO().WantCaptureMouse) return;
    GLFWwindow* window = mWindow.get();
    double x, y;
    glfwGetCursorPos(window, &x, &y);
    const bool down = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    render::Camera& camera = mSettings.camera;
    if (down && mDragging) {
        if (camera.lookAt) {
            camera.lookAt = false;
            camera = render::frameMesh(camera, mScene.mesh, true);
        }
        camera.yawDegrees -= float(x - mLastX) * 0.4f;
        camera.pitchDegrees =
            std::clamp(camera.pitchDegrees + float(y - mLastY) * 0.4f, -89.0f, 89.0f);
    }
    mDragging = down, mLastX = x, mLastY = y;
    const float wheel = ImGui::GetIO().MouseWheel;
    if (wheel != 0) camera.distance *= std::pow(0.9f, wheel);
}

Result<bool> Viewer::frame() {
    GLFWwindow* window = mWindow.get();
    const bool interactive = mOptions.screenshot.empty();
    glfwPollEvents();
    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    if (width <= 0 || height <= 0) return true;
    for (auto& t : mTargets)
        if (!t || t->width() != width || t->height() != height)
            t = std::make_unique<render::Framebuffer>(width, height, mScene.description.samples);
    if (interactive) handleInput();
    const bool both = mSplit && mLeft != mRight;
    const std::string* sides[2] = {&mLeft, &mRight};
    for (int side = 0; side < (both ? 2 : 1); ++side) {
        ViewTechnique& t = get(*sides[side]);
        mTargets[side]->bindForDrawing();
        if (t.error.empty())
            mRenderer->draw(*t.technique, mSettings, t.values, 0, 0, width, height);
        else {
            glClearColor(0.3f, 0, 0, 1);
            glClear(GL_COLOR_BUFFER_BIT);
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    mPresent->use();
    glProgramUniform1f(mPresent->id(), mSplitLocation, both ? mSplitAt : 1.0f);
    glBindTextureUnit(render::kTexturePresentLeft, mTargets[0]->resolvedTexture());
    glBindTextureUnit(render::kTexturePresentRight, mTargets[both ? 1 : 0]->resolvedTexture());
    mEmptyVertexArray->bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ++mFrame;
    const bool lastFrame = mOptions.frames > 0 && mFrame >= mOptions.frames;
    const bool keyDown = interactive && !ImGui::GetIO().WantCaptureKeyboard &&
                         glfwGetKey(window, GLFW_KEY_S) == GLFW_PRESS;
    const bool keyShot = keyDown && !mKeyWasDown;
    mKeyWasDown = keyDown;
    if ((lastFrame && !interactive) || keyShot) {
        const std::string path = lastFrame && !interactive
                                     ? mOptions.screenshot
                                     : fmt::format("meso_view_{:03d}.png", mScreenshotCount++);
        MESO_TRY(writeScreenshot(path, readBackBuffer(width, height)));
        mMessage = "saved " + path;
    }
    if (interactive) {
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        drawPanel();
        ImGui::Render();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }
    glfwSwapBuffers(window);
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - mPrevious).count();
    mPrevious = now;
    mFrameMs = mFrameMs == 0 ? ms : 0.9 * mFrameMs + 0.1 * ms;
    if (mFrame > 1) mFrameTimes.push_back(ms); // the first frame compiles shaders
    return !lastFrame;
}

void Viewer::reportFps() const {
    if (mFrameTimes.empty()) return;
    double sum = 0;
    for (double t : mFrameTimes) sum += t;
    const double mean = sum / double(mFrameTimes.size());
    std::printf("view %s %dx%d: %.2f ms/frame, %.1f fps over %zu frames (%s)\n", mLeft.c_str(),
                mScene.description.width, mScene.description.height, mean, 1000.0 / mean,
                mFrameTimes.size(), mInfo.renderer.c_str());
}

int runView(CLI::App& sub, const ViewOptions& options) {
    Result<render::SceneDescription> description = buildSceneDescription(sub, options.scene);
    if (!description) return reportError(description.error());
    std::vector<std::string> techniqueList = {description->technique};
    if (!options.compare.empty())
        techniqueList.push_back(currentTechniqueNameWithNotice(options.compare));
    render::SceneNeeds needs;
    bool compatibility = false;
    for (const std::string& name : techniqueList) {
        Result<std::unique_ptr<render::Technique>> t = render::createTechnique(name);
        if (!t) return reportError(t.error());
        const render::TechniqueInfo& info = (*t)->info();
        // The same checks as meso render's: the technique's own, then its parameters.
        std::vector<std::string> warnings;
        if (Status s = (*t)->checkInput(description->parameters, description->material, warnings);
            !s)
            return reportError(s.error());
        for (const std::string& w : warnings) warn(w);
        needs.uvs |= info.needs.uvs;
        needs.tangents |= info.needs.tangents;
        needs.maps.insert(needs.maps.end(), info.needs.maps.begin(), info.needs.maps.end());
        compatibility |= info.profile == render::GlProfile::kCompatibility45;
        if (Result<render::TechniqueBlock> v =
                render::techniqueValues(info, description->parameters);
            !v)
            return reportError(v.error());
    }
    if (!options.screenshot.empty()) {
        if (!isWritableImageExtension(options.screenshot))
            return reportError(
                outputError(options.screenshot, "not an image format meso can write"));
        const std::vector<std::string> outputs = {options.screenshot};
        if (Status s = checkOutputs(outputs, sceneInputs(*description)); !s)
            return reportError(s.error());
    }
    Result<render::LoadedScene> scene = render::loadScene(*description, needs);
    if (!scene) return reportError(scene.error());
    for (const std::string& w : scene->warnings) warn(w);
    // The viewer can switch to any technique: give the mesh tangents now if it has UVs.
    if (scene->mesh.hasUvs())
        if (Status s = render::ensureTangents(*scene); !s) warn(s.error().message());

    Result<std::unique_ptr<Viewer>> viewer =
        Viewer::init(std::move(*scene), options, techniqueList, compatibility);
    if (!viewer) return reportError(viewer.error());
    while ((*viewer)->open()) {
        Result<bool> more = (*viewer)->frame();
        if (!more) return reportError(more.error());
        if (!*more) break;
    }
    if (options.reportFps) (*viewer)->reportFps();
    return 0;
}

} // namespace

RunCommand addViewCommand(CLI::App& parent, const GlobalOptions&) {
    auto options = std::make_shared<ViewOptions>();
    CLI::App* sub =
        parent.add_subcommand("view", "interactive viewer (GLFW window, Dear ImGui panel)");
    addSceneFlags(*sub, options->scene);
    addChoice(*sub, "--compare", options->compare, render::techniqueNames(),
              "second technique, shown split-screen on the right", oldTechniqueNames());
    sub->add_option("--screenshot", options->screenshot,
                    "write the last frame (without the panel) to this image and exit");
    sub->add_option("--frames", options->frames, "frames to draw, then exit (0: until closed)")
        ->check(CLI::Range(0, 1000000));
    sub->add_flag("--report-fps", options->reportFps, "print the mean frame time when done");
    return [options, sub] {
        if (!options->screenshot.empty() && options->frames == 0) options->frames = 1;
        return runView(*sub, *options);
    };
}

} // namespace meso::cli
