// Draws a loaded scene with a technique into the bound framebuffer: uploads the mesh and maps
// once, fills the three uniform blocks each frame, binds them and the textures at the points of
// bindings.h, clears, and calls the technique. Needs a current context for its whole life.
#pragma once

#include <meso/render/bindings.h>
#include <meso/render/gpu_mesh.h>
#include <meso/render/scene.h>
#include <meso/render/technique.h>
#include <meso/render/texture.h>

#include <memory>
#include <optional>

namespace meso::render {

// What may change between frames (the viewer's panel edits these).
struct FrameSettings {
    Camera camera;
    PointLight light;
    Material material;
    glm::vec3 background{0.0f};
    float sceneRadius = 1.0f;
    bool mapEnabled[kMapSlotCount] = {true, true, true, true};
};

// The settings a loaded scene starts with.
FrameSettings initialFrameSettings(const LoadedScene& scene);

// The blocks for one frame at width × height pixels (model = identity: object = world space).
FrameBlock makeFrameBlock(const FrameSettings& settings, int width, int height);
MaterialBlock makeMaterialBlock(const Material& material);

class SceneRenderer {
public:
    explicit SceneRenderer(const LoadedScene& scene); // keeps a reference to scene.mesh
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    // Clears the bound framebuffer's viewport (x, y, width, height) and draws into it. The
    // projection's aspect ratio is width / height.
    void draw(Technique& technique, const FrameSettings& settings, const TechniqueBlock& values,
              int x, int y, int width, int height);

private:
    const Mesh& mMesh;
    GpuMesh mGpuMesh;
    Texture mMaps[kMapSlotCount]; // empty where the scene has no map
    Texture mDefaults[kMapSlotCount];
    bool mTopRowFirst[kMapSlotCount] = {}; // mMaps[s] holds ASTC blocks as the file does
    unsigned mBuffers[3] = {};
};

// GL_TIME_ELAPSED queries around frames: ms of GPU time per frame.
class GpuTimer {
public:
    GpuTimer();
    ~GpuTimer();
    GpuTimer(const GpuTimer&) = delete;
    GpuTimer& operator=(const GpuTimer&) = delete;
    void begin();
    void end();
    // Waits for the result of the last begin/end pair; milliseconds.
    double milliseconds() const;

private:
    unsigned mQuery = 0;
};

} // namespace meso::render
