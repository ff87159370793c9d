// meso view: the scene in a window (GLFW, OpenGL 4.5) with a Dear ImGui panel: technique and
// its parameters, a split-screen comparison of two techniques, light, camera, material, map
// switches, frame time, and a screenshot key. Left drag orbits, the wheel zooms.
// `--screenshot FILE --frames N` renders N frames, writes the last one (without the panel) and
// exits, so scripts and tests can drive it; `--report-fps` prints the frame rate it held.
#include "command.h"
#include "render_options.h"

#include <meso/core/atomic_file.h>
#include <meso/io/image_io.h>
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

namespace meso::cli {

namespace {

struct ViewOptions {
    SceneFlags scene;
    std::string compare; // second technique for the split view
    std::string screenshot;
    int frames = 0; // 0: run until closed
    bool reportFps = false;
};

// A technique prepared on the window's context, with its parameter values.
struct ViewTechnique {
    std::unique_ptr<render::Technique> technique;
    render::TechniqueBlock values{};
    std::string error; // why it cannot run here (shown in the panel)
};

struct Viewer {
    GLFWwindow* window = nullptr;
    render::LoadedScene scene;
    render::FrameSettings settings;
    std::map<std::string, ViewTechnique> techniques;
    std::vector<std::string> names;
    std::string left, right;
    bool split = false;
    float splitAt = 0.5f;
    bool compatibility = false;
    std::map<std::string, float> parameters;
    double frameMs = 0; // smoothed
    int screenshotCount = 0;
    std::string message;

    ViewTechnique& get(const std::string& name) {
        auto it = techniques.find(name);
        if (it != techniques.end()) return it->second;
        ViewTechnique& v = techniques[name];
        Result<std::unique_ptr<render::Technique>> t = render::createTechnique(name);
        v.technique = std::move(*t);
        const render::TechniqueInfo& info = v.technique->info();
        Result<render::TechniqueBlock> values = render::techniqueValues(info, {});
        v.values = *values;
        for (const auto& [key, value] : parameters)
            for (const render::TechniqueParameter& p : info.parameters)
                if (p.name == key) v.values.values[p.slot / 4][p.slot % 4] = value;
        if (info.profile == render::GlProfile::kCompatibility45 && !compatibility)
            v.error = "needs a compatibility-profile window (start with --technique " + name + ")";
        else if (info.needs.uvs && !scene.mesh.hasUvs())
            v.error = "needs UVs";
        else if (Status s = v.technique->prepare(); !s)
            v.error = s.error().message();
        return v;
    }
};

void panel(Viewer& v) {
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("meso view");
    ImGui::Text("%.2f ms/frame (%.1f fps)", v.frameMs, v.frameMs > 0 ? 1000.0 / v.frameMs : 0.0);
    auto combo = [&v](const char* label, std::string& current) {
        if (ImGui::BeginCombo(label, current.c_str())) {
            for (const std::string& n : v.names)
                if (ImGui::Selectable(n.c_str(), n == current)) current = n;
            ImGui::EndCombo();
        }
    };
    combo("technique", v.left);
    ImGui::Checkbox("split-screen", &v.split);
    if (v.split) {
        combo("right", v.right);
        ImGui::SliderFloat("split", &v.splitAt, 0.05f, 0.95f);
    }
    for (const std::string* name : {&v.left, &v.right}) {
        if (name == &v.right && !v.split) continue;
        ViewTechnique& t = v.get(*name);
        if (!t.error.empty())
            ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s: %s", name->c_str(), t.error.c_str());
        for (const render::TechniqueParameter& p : t.technique->info().parameters)
            ImGui::SliderFloat(fmt::format("{} ({})", p.name, *name).c_str(),
                               &t.values.values[p.slot / 4][p.slot % 4], p.minValue, p.maxValue);
    }
    if (ImGui::CollapsingHeader("camera", ImGuiTreeNodeFlags_DefaultOpen)) {
        render::Camera& c = v.settings.camera;
        if (c.lookAt) ImGui::TextUnformatted("look-at camera (drag to switch to orbit)");
        ImGui::SliderFloat("yaw", &c.yawDegrees, -180, 180);
        ImGui::SliderFloat("pitch", &c.pitchDegrees, -89, 89);
        ImGui::SliderFloat("distance", &c.distance, 0.01f * v.scene.radius, 20 * v.scene.radius,
                           "%.3f", ImGuiSliderFlags_Logarithmic);
        ImGui::SliderFloat("fov", &c.fovYDegrees, 5, 120);
    }
    if (ImGui::CollapsingHeader("light", ImGuiTreeNodeFlags_DefaultOpen)) {
        render::PointLight& l = v.settings.light;
        const float r = 4 * v.scene.radius;
        ImGui::SliderFloat3("position", &l.positionWorld.x, -r, r);
        ImGui::ColorEdit3("colour", &l.color.x);
        ImGui::SliderFloat("intensity", &l.intensity, 0, 10);
        ImGui::InputFloat3("attenuation", &l.attenuation.x);
    }
    if (ImGui::CollapsingHeader("material", ImGuiTreeNodeFlags_DefaultOpen)) {
        render::Material& m = v.settings.material;
        ImGui::ColorEdit3("albedo", &m.albedo.x);
        ImGui::ColorEdit3("specular", &m.specular.x);
        ImGui::SliderFloat("ambient", &m.ambient, 0, 1);
        ImGui::SliderFloat("shininess", &m.shininess, 1, 512, "%.1f", ImGuiSliderFlags_Logarithmic);
        ImGui::SliderFloat("height scale", &m.heightScale, 0, 0.5f);
        ImGui::Checkbox("Phong lobe (R.V)", &m.phongSpecular);
    }
    if (ImGui::CollapsingHeader("maps", ImGuiTreeNodeFlags_DefaultOpen))
        for (int s = 0; s < render::kMapSlotCount; ++s) {
            const bool present = v.scene.maps[s].has_value();
            ImGui::BeginDisabled(!present);
            ImGui::Checkbox(fmt::format("{} map{}", render::mapSlotName(render::MapSlot(s)),
                                        present ? "" : " (none)")
                                .c_str(),
                            &v.settings.mapEnabled[s]);
            ImGui::EndDisabled();
        }
    ImGui::TextUnformatted("drag: orbit, wheel: zoom, S: screenshot");
    if (!v.message.empty()) ImGui::TextUnformatted(v.message.c_str());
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

int runView(CLI::App& sub, const ViewOptions& options) {
    Result<render::SceneDescription> description = buildSceneDescription(sub, options.scene);
    if (!description) return reportError(description.error());
    std::vector<std::string> techniqueList = {description->technique};
    if (!options.compare.empty()) techniqueList.push_back(options.compare);
    render::SceneNeeds needs;
    bool compatibility = false;
    for (const std::string& name : techniqueList) {
        Result<std::unique_ptr<render::Technique>> t = render::createTechnique(name);
        if (!t) return reportError(t.error());
        const render::TechniqueInfo& info = (*t)->info();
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
    Viewer v;
    {
        Result<render::LoadedScene> scene = render::loadScene(*description, needs);
        if (!scene) return reportError(scene.error());
        v.scene = std::move(*scene);
    }
    for (const std::string& w : v.scene.warnings) warn(w);
    // The viewer can switch to any technique: give the mesh tangents now if it has UVs.
    if (v.scene.mesh.hasUvs())
        if (Status s = render::ensureTangents(v.scene); !s) warn(s.error().message());

    if (!glfwInit()) {
        Error e;
        e.code = ExitCode::kMissingFeature;
        e.problem = "meso view needs a window system (no display found; for headless use "
                    "meso render, or run under xvfb-run)";
        return reportError(e);
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE,
                   compatibility ? GLFW_OPENGL_COMPAT_PROFILE : GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_RESIZABLE, options.screenshot.empty() ? GLFW_TRUE : GLFW_FALSE);
    v.window = glfwCreateWindow(v.scene.description.width, v.scene.description.height, "meso view",
                                nullptr, nullptr);
    if (!v.window) {
        glfwTerminate();
        Error e;
        e.code = ExitCode::kMissingFeature;
        e.problem =
            fmt::format("meso view needs an OpenGL 4.5 {} profile window, which the display "
                        "does not offer",
                        compatibility ? "compatibility" : "core");
        return reportError(e);
    }
    glfwMakeContextCurrent(v.window);
    glfwSwapInterval(0);
    render::installDebugOutput();
    const render::GlInfo info = render::queryCurrentContext("GLFW window");
    if (info.major * 10 + info.minor < 45) {
        glfwDestroyWindow(v.window);
        glfwTerminate();
        Error e;
        e.code = ExitCode::kMissingFeature;
        e.problem = fmt::format("OpenGL 4.5 is needed; found OpenGL {}.{} ({}) in a GLFW window",
                                info.major, info.minor, info.renderer);
        return reportError(e);
    }
    int status = 0;
    {
        v.compatibility = compatibility;
        v.names = render::techniqueNames();
        v.left = description->technique;
        v.right = options.compare.empty() ? "phong" : options.compare;
        v.split = !options.compare.empty();
        v.parameters = description->parameters;
        v.settings = render::initialFrameSettings(v.scene);
        for (const std::string& name : techniqueList)
            if (ViewTechnique& t = v.get(name); !t.error.empty()) {
                status =
                    reportError(inputError("", fmt::format("technique '{}': {}", name, t.error)));
                break;
            }
        Result<render::GlProgram> present =
            render::buildProgram({"present/present.vert", "present/present.frag"});
        if (!present) status = reportError(present.error());
        if (status != 0) {
            v.techniques.clear();
            glfwDestroyWindow(v.window);
            glfwTerminate();
            return status;
        }
        const GLint splitLocation = glGetUniformLocation(present->id(), "uSplit");
        const bool interactive = options.screenshot.empty();
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;
        ImGui_ImplGlfw_InitForOpenGL(v.window, true);
        ImGui_ImplOpenGL3_Init("#version 450");

        render::SceneRenderer renderer(v.scene);
        GLuint emptyVertexArray = 0;
        glCreateVertexArrays(1, &emptyVertexArray);
        std::unique_ptr<render::Framebuffer> targets[2];
        double lastX = 0, lastY = 0;
        bool dragging = false, keyWasDown = false;
        int frame = 0;
        std::vector<double> frameTimes;
        auto previous = std::chrono::steady_clock::now();
        while (!glfwWindowShouldClose(v.window)) {
            glfwPollEvents();
            int width = 0, height = 0;
            glfwGetFramebufferSize(v.window, &width, &height);
            if (width <= 0 || height <= 0) continue;
            for (auto& t : targets)
                if (!t || t->width() != width || t->height() != height)
                    t = std::make_unique<render::Framebuffer>(width, height,
                                                              v.scene.description.samples);
            // Mouse: orbit and zoom unless the panel has the mouse.
            if (interactive && !ImGui::GetIO().WantCaptureMouse) {
                double x, y;
                glfwGetCursorPos(v.window, &x, &y);
                const bool down =
                    glfwGetMouseButton(v.window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
                if (down && dragging) {
                    if (v.settings.camera.lookAt) {
                        v.settings.camera.lookAt = false;
                        v.settings.camera =
                            render::frameMesh(v.settings.camera, v.scene.mesh, true);
                    }
                    v.settings.camera.yawDegrees -= float(x - lastX) * 0.4f;
                    v.settings.camera.pitchDegrees = std::clamp(
                        v.settings.camera.pitchDegrees + float(y - lastY) * 0.4f, -89.0f, 89.0f);
                }
                dragging = down, lastX = x, lastY = y;
                const float wheel = ImGui::GetIO().MouseWheel;
                if (wheel != 0) v.settings.camera.distance *= std::pow(0.9f, wheel);
            }
            const bool both = v.split && v.left != v.right;
            const std::string* sides[2] = {&v.left, &v.right};
            for (int side = 0; side < (both ? 2 : 1); ++side) {
                ViewTechnique& t = v.get(*sides[side]);
                targets[side]->bindForDrawing();
                if (t.error.empty())
                    renderer.draw(*t.technique, v.settings, t.values, 0, 0, width, height);
                else {
                    glClearColor(0.3f, 0, 0, 1);
                    glClear(GL_COLOR_BUFFER_BIT);
                }
            }
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glViewport(0, 0, width, height);
            glDisable(GL_DEPTH_TEST);
            present->use();
            glProgramUniform1f(present->id(), splitLocation, both ? v.splitAt : 1.0f);
            glBindTextureUnit(render::kTexturePresentLeft, targets[0]->resolvedTexture());
            glBindTextureUnit(render::kTexturePresentRight,
                              targets[both ? 1 : 0]->resolvedTexture());
            glBindVertexArray(emptyVertexArray);
            glDrawArrays(GL_TRIANGLES, 0, 3);
            ++frame;
            const bool lastFrame = options.frames > 0 && frame >= options.frames;
            const bool keyDown = interactive && !ImGui::GetIO().WantCaptureKeyboard &&
                                 glfwGetKey(v.window, GLFW_KEY_S) == GLFW_PRESS;
            const bool keyShot = keyDown && !keyWasDown;
            keyWasDown = keyDown;
            if ((lastFrame && !options.screenshot.empty()) || keyShot) {
                const std::string path =
                    lastFrame && !options.screenshot.empty()
                        ? options.screenshot
                        : fmt::format("meso_view_{:03d}.png", v.screenshotCount++);
                if (Status s = writeScreenshot(path, readBackBuffer(width, height)); !s) {
                    status = reportError(s.error());
                    break;
                }
                v.message = "saved " + path;
            }
            if (interactive) {
                ImGui_ImplOpenGL3_NewFrame();
                ImGui_ImplGlfw_NewFrame();
                ImGui::NewFrame();
                panel(v);
                ImGui::Render();
                ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            }
            glfwSwapBuffers(v.window);
            const auto now = std::chrono::steady_clock::now();
            const double ms = std::chrono::duration<double, std::milli>(now - previous).count();
            previous = now;
            v.frameMs = v.frameMs == 0 ? ms : 0.9 * v.frameMs + 0.1 * ms;
            if (frame > 1) frameTimes.push_back(ms); // the first frame compiles shaders
            if (lastFrame) break;
        }
        if (options.reportFps && !frameTimes.empty()) {
            double sum = 0;
            for (double t : frameTimes) sum += t;
            const double mean = sum / double(frameTimes.size());
            std::printf("view %s %dx%d: %.2f ms/frame, %.1f fps over %zu frames (%s)\n",
                        v.left.c_str(), v.scene.description.width, v.scene.description.height, mean,
                        1000.0 / mean, frameTimes.size(), info.renderer.c_str());
        }
        glDeleteVertexArrays(1, &emptyVertexArray);
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
        v.techniques.clear();
    }
    glfwDestroyWindow(v.window);
    glfwTerminate();
    return status;
}

} // namespace

RunCommand addViewCommand(CLI::App& parent, const GlobalOptions&) {
    auto options = std::make_shared<ViewOptions>();
    CLI::App* sub =
        parent.add_subcommand("view", "interactive viewer (GLFW window, Dear ImGui panel)");
    addSceneFlags(*sub, options->scene);
    addChoice(*sub, "--compare", options->compare, render::techniqueNames(),
              "second technique, shown split-screen on the right");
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
