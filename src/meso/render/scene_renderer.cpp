#include <meso/render/scene_renderer.h>

#include <meso/render/compressed_texture.h>

#include <epoxy/gl.h>

#include <glm/gtc/matrix_inverse.hpp>

namespace meso::render {

namespace {

constexpr TextureKind kSlotKinds[kMapSlotCount] = {TextureKind::kColor, TextureKind::kNormal,
                                                   TextureKind::kHeight, TextureKind::kGloss};

} // namespace

FrameSettings initialFrameSettings(const LoadedScene& scene) {
    FrameSettings s;
    s.camera = scene.description.camera;
    s.light = scene.description.light;
    s.material = scene.description.material;
    s.background = scene.description.background;
    s.sceneRadius = scene.radius;
    return s;
}

FrameBlock makeFrameBlock(const FrameSettings& settings, int width, int height) {
    FrameBlock f{};
    f.model = glm::mat4(1.0f);
    f.view = viewMatrix(settings.camera);
    f.projection =
        projectionMatrix(settings.camera, float(width) / float(height), settings.sceneRadius);
    f.modelView = f.view * f.model;
    f.normalModel = glm::inverseTranspose(f.model);
    f.normalModelView = glm::inverseTranspose(f.modelView);
    const glm::vec3 eye = cameraEye(settings.camera);
    f.cameraWorld = glm::vec4(eye, 1.0f);
    f.lightWorld = glm::vec4(settings.light.positionWorld, 1.0f);
    f.lightColor = glm::vec4(settings.light.color * settings.light.intensity, 0.0f);
    f.lightAttenuation = glm::vec4(settings.light.attenuation, 0.0f);
    f.viewport = glm::vec4(float(width), float(height), 1.0f / float(width), 1.0f / float(height));
    const glm::mat4 objectFromWorld = glm::inverse(f.model);
    f.cameraObject = objectFromWorld * f.cameraWorld;
    f.lightObject = objectFromWorld * f.lightWorld;
    return f;
}

MaterialBlock makeMaterialBlock(const Material& material) {
    MaterialBlock m{};
    m.albedo = glm::vec4(material.albedo, 1.0f);
    m.specular = glm::vec4(material.specular, 1.0f);
    m.ambient = material.ambient;
    m.shininess = material.shininess;
    m.heightScale = material.heightScale;
    m.specularModel = material.phongSpecular ? kSpecularPhong : kSpecularBlinnPhong;
    return m;
}

SceneRenderer::SceneRenderer(const LoadedScene& scene) : mMesh(scene.mesh), mGpuMesh(scene.mesh) {
    for (int s = 0; s < kMapSlotCount; ++s) {
        // Blocks as they are where the GL takes them (0: it does not, e.g. S3TC or ASTC without
        // its extension), else the decoded texels. ASTC heights go up decoded: the marchers
        // address height texels directly, and ASTC's rows stay top first (lib/maps.glsl).
        const std::optional<BlockTexture>& blockMap = scene.blockMaps[s];
        const bool asBlocks = blockMap && !(s == int(MapSlot::kHeight) && topRowFirst(*blockMap));
        const unsigned blocks =
            asBlocks ? uploadBlockTexture(*blockMap, s == int(MapSlot::kAlbedo)) : 0;
        if (blocks) {
            mMaps[s] = Texture(blocks);
            mTopRowFirst[s] = topRowFirst(*blockMap);
        } else if (scene.maps[s])
            mMaps[s] = Texture::fromMap(*scene.maps[s], kSlotKinds[s]);
        mDefaults[s] = Texture::fromMap(defaultMapImage(kSlotKinds[s]), kSlotKinds[s]);
    }
    glCreateBuffers(3, mBuffers);
    glNamedBufferStorage(mBuffers[0], sizeof(FrameBlock), nullptr, GL_DYNAMIC_STORAGE_BIT);
    glNamedBufferStorage(mBuffers[1], sizeof(MaterialBlock), nullptr, GL_DYNAMIC_STORAGE_BIT);
    glNamedBufferStorage(mBuffers[2], sizeof(TechniqueBlock), nullptr, GL_DYNAMIC_STORAGE_BIT);
}

SceneRenderer::~SceneRenderer() { glDeleteBuffers(3, mBuffers); }

void SceneRenderer::draw(Technique& technique, const FrameSettings& settings,
                         const TechniqueBlock& values, int x, int y, int width, int height) {
    const FrameBlock frame = makeFrameBlock(settings, width, height);
    MaterialBlock material = makeMaterialBlock(settings.material);
    for (int s = 0; s < kMapSlotCount; ++s)
        material.mapTopRowFirst[s] = mTopRowFirst[s] && settings.mapEnabled[s] ? 1 : 0;
    glNamedBufferSubData(mBuffers[0], 0, sizeof(frame), &frame);
    glNamedBufferSubData(mBuffers[1], 0, sizeof(material), &material);
    glNamedBufferSubData(mBuffers[2], 0, sizeof(values), &values);
    glBindBufferBase(GL_UNIFORM_BUFFER, kBlockFrame, mBuffers[0]);
    glBindBufferBase(GL_UNIFORM_BUFFER, kBlockMaterial, mBuffers[1]);
    glBindBufferBase(GL_UNIFORM_BUFFER, kBlockTechnique, mBuffers[2]);
    for (int s = 0; s < kMapSlotCount; ++s) {
        const bool use = mMaps[s] && settings.mapEnabled[s];
        (use ? mMaps[s] : mDefaults[s]).bind(s);
    }
    glViewport(x, y, width, height);
    glScissor(x, y, width, height);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(settings.background.x, settings.background.y, settings.background.z, 1.0f);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    technique.draw(DrawContext{mGpuMesh, mMesh, frame, material, values});
}

GpuTimer::GpuTimer() { glCreateQueries(GL_TIME_ELAPSED, 1, &mQuery); }
GpuTimer::~GpuTimer() { glDeleteQueries(1, &mQuery); }
void GpuTimer::begin() { glBeginQuery(GL_TIME_ELAPSED, mQuery); }
void GpuTimer::end() { glEndQuery(GL_TIME_ELAPSED); }
double GpuTimer::milliseconds() const {
    GLuint64 ns = 0;
    glGetQueryObjectui64v(mQuery, GL_QUERY_RESULT, &ns);
    return double(ns) * 1e-6;
}

} // namespace meso::render
