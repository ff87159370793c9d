// What `meso render` and `meso view` draw: a mesh, its maps, a camera, a point light and a
// Blinn-Phong material, with the technique and its parameters. Given as command-line flags or
// as a JSON scene file (format in docs/ALGORITHMS.md, ## Renderer); paths in a scene file are
// relative to the file's folder.
#pragma once

#include <meso/core/image.h>
#include <meso/core/result.h>
#include <meso/io/texture/block_texture.h>
#include <meso/mesh/mesh.h>
#include <meso/render/camera.h>

#include <glm/glm.hpp>

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace meso::render {

struct PointLight {
    bool placed = false;            // false: put it above-left of the camera (defaultLightPosition)
    glm::vec3 positionWorld{0};     // world space
    glm::vec3 color{1.0f};          // linear RGB
    float intensity = 1.0f;         // multiplies colour
    glm::vec3 attenuation{1, 0, 0}; // 1 / (c + l·d + q·d²), d in world units
};

struct Material {
    glm::vec3 albedo{0.8f};     // linear RGB, multiplies the albedo map
    glm::vec3 specular{0.4f};   // linear RGB
    float ambient = 0.05f;      // share of albedo seen without the light
    float shininess = 48.0f;    // Blinn-Phong exponent; the gloss map multiplies it
    float heightScale = 0.05f;  // bump: mesh units per unit of height (see bindings.h)
    bool phongSpecular = false; // true: Phong's R·V lobe (arb-legacy's model) instead of N·H
};

// The maps a scene may have, in texture-unit order (bindings.h).
enum class MapSlot { kAlbedo = 0, kNormal = 1, kHeight = 2, kGloss = 3 };
inline constexpr int kMapSlotCount = 4;
const char* mapSlotName(MapSlot slot); // "albedo", "normal", "height", "gloss"

struct SceneDescription {
    std::string meshPath;
    std::string mapPaths[kMapSlotCount]; // empty: no map
    std::string technique = "phong";
    std::map<std::string, float> parameters; // technique parameters by name
    Camera camera;
    bool cameraTargetSet = false; // false: target the mesh's bounding-box centre
    PointLight light;
    Material material;
    int width = 1280, height = 720;
    int samples = 1;            // MSAA samples
    glm::vec3 background{0.0f}; // linear RGB
};

// Reads a JSON scene file. Errors name the file and the key ("camera.yaw: expected a number").
Result<SceneDescription> readSceneFile(const std::string& path);
// The same from the file's text; `path` names it in errors and resolves relative paths.
Result<SceneDescription> parseSceneJson(std::string_view text, const std::string& path);

// The light's position where the scene does not place it: above and to the left of the eye,
// 1.5 × the eye's distance from the target.
glm::vec3 defaultLightPosition(const Camera& camera);

// A loaded scene: the mesh (with normals, and tangents when asked), the maps as linear float
// images (albedo's sRGB curve undone), the camera framed on the mesh, and the notes the loader
// wants the user to see (normals computed, sRGB-tagged normal map read as linear, ...).
struct LoadedScene {
    SceneDescription description;
    Mesh mesh;
    float radius = 1; // bounding-sphere radius about the camera target's box centre
    std::optional<Image> maps[kMapSlotCount];
    // Maps read from DDS / KTX2 files, every level flipped for upload (compressed_texture.h):
    // the renderer uploads these blocks instead of `maps` (which holds their decoded level 0).
    std::optional<BlockTexture> blockMaps[kMapSlotCount];
    std::vector<std::string> warnings;
    bool normalsComputed = false; // the mesh file had none: loadScene computed vertex normals
};

// What a technique needs from the scene (technique.h fills it).
struct SceneNeeds {
    bool uvs = false;
    bool tangents = false;
    std::vector<MapSlot> maps; // maps that must be given
};

// Loads the mesh and maps. Errors: unreadable mesh or map (kInput, naming the file), a mesh
// without UVs for a technique that needs them ("technique 'normal' needs UVs"), a required map
// missing ("technique 'bump' needs a height map (--height)"), a normal map with fewer than 3
// channels. Warnings: normals computed, a normal map tagged sRGB or not looking like a
// tangent-space normal map.
Result<LoadedScene> loadScene(const SceneDescription& description, const SceneNeeds& needs);

// Gives `scene` tangents if it has none (MikkTSpace via tangent/tangent_space.h).
Status ensureTangents(LoadedScene& scene);

} // namespace meso::render
