#include <meso/render/scene.h>

#include <meso/io/image_io.h>
#include <meso/io/mesh_io.h>
#include <meso/io/normal_map_file.h>
#include <meso/maps/normal_map_detect.h>
#include <meso/render/compressed_texture.h>
#include <meso/tangent/tangent_space.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace meso::render {

namespace {

using nlohmann::json;

struct JsonReader {
    std::string path;
    std::optional<Error> error;

    void fail(const std::string& key, const std::string& problem) {
        if (!error) error = inputError(path, problem, key);
    }
    void number(const json& object, const char* key, const std::string& where, float& out) {
        if (!object.contains(key)) return;
        if (!object[key].is_number()) return fail(where + key, "expected a number");
        out = object[key].get<float>();
    }
    void integer(const json& object, const char* key, const std::string& where, int& out) {
        if (!object.contains(key)) return;
        if (!object[key].is_number_integer()) return fail(where + key, "expected an integer");
        out = object[key].get<int>();
    }
    bool vec3(const json& object, const char* key, const std::string& where, glm::vec3& out) {
        if (!object.contains(key)) return false;
        const json& v = object[key];
        if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() ||
            !v[2].is_number()) {
            fail(where + key, "expected an array of 3 numbers");
            return false;
        }
        out = {v[0].get<float>(), v[1].get<float>(), v[2].get<float>()};
        return true;
    }
    void text(const json& object, const char* key, const std::string& where, std::string& out) {
        if (!object.contains(key)) return;
        if (!object[key].is_string()) return fail(where + key, "expected a string");
        out = object[key].get<std::string>();
    }
};

} // namespace

const char* mapSlotName(MapSlot slot) {
    switch (slot) {
    case MapSlot::kAlbedo: return "albedo";
    case MapSlot::kNormal: return "normal";
    case MapSlot::kHeight: return "height";
    case MapSlot::kGloss: return "gloss";
    }
    return "?";
}

Result<SceneDescription> readSceneFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) return inputError(path, "cannot open scene file");
    json root = json::parse(in, nullptr, false);
    if (root.is_discarded() || !root.is_object())
        return inputError(path, "not a JSON object (scene file)");
    SceneDescription scene;
    JsonReader r{path, {}};
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    auto resolve = [&folder](std::string& file) {
        if (!file.empty() && std::filesystem::path(file).is_relative())
            file = (folder / file).lexically_normal().string();
    };
    r.text(root, "mesh", "", scene.meshPath);
    resolve(scene.meshPath);
    for (int s = 0; s < kMapSlotCount; ++s) {
        r.text(root, mapSlotName(MapSlot(s)), "", scene.mapPaths[s]);
        resolve(scene.mapPaths[s]);
    }
    r.text(root, "technique", "", scene.technique);
    if (root.contains("size")) {
        const json& size = root["size"];
        if (!size.is_array() || size.size() != 2 || !size[0].is_number_integer() ||
            !size[1].is_number_integer())
            r.fail("size", "expected [width, height]");
        else
            scene.width = size[0].get<int>(), scene.height = size[1].get<int>();
    }
    r.integer(root, "samples", "", scene.samples);
    r.vec3(root, "background", "", scene.background);
    if (root.contains("camera")) {
        const json& c = root["camera"];
        r.number(c, "yaw", "camera.", scene.camera.yawDegrees);
        r.number(c, "pitch", "camera.", scene.camera.pitchDegrees);
        r.number(c, "distance", "camera.", scene.camera.distance);
        r.number(c, "fov", "camera.", scene.camera.fovYDegrees);
        scene.cameraTargetSet = r.vec3(c, "target", "camera.", scene.camera.target);
        scene.camera.lookAt = r.vec3(c, "eye", "camera.", scene.camera.eye);
        r.vec3(c, "up", "camera.", scene.camera.up);
    }
    if (root.contains("light")) {
        const json& l = root["light"];
        scene.light.placed = r.vec3(l, "position", "light.", scene.light.positionWorld);
        r.vec3(l, "color", "light.", scene.light.color);
        r.number(l, "intensity", "light.", scene.light.intensity);
        r.vec3(l, "attenuation", "light.", scene.light.attenuation);
    }
    if (root.contains("material")) {
        const json& m = root["material"];
        r.vec3(m, "albedo", "material.", scene.material.albedo);
        r.vec3(m, "specular", "material.", scene.material.specular);
        r.number(m, "ambient", "material.", scene.material.ambient);
        r.number(m, "shininess", "material.", scene.material.shininess);
        r.number(m, "height_scale", "material.", scene.material.heightScale);
        std::string model = "blinn-phong";
        r.text(m, "specular_model", "material.", model);
        if (model != "blinn-phong" && model != "phong")
            r.fail("material.specular_model", "expected 'blinn-phong' or 'phong'");
        scene.material.phongSpecular = model == "phong";
    }
    if (root.contains("parameters")) {
        const json& p = root["parameters"];
        if (!p.is_object())
            r.fail("parameters", "expected an object of numbers");
        else
            for (const auto& [key, value] : p.items()) {
                if (!value.is_number())
                    r.fail("parameters." + key, "expected a number");
                else
                    scene.parameters[key] = value.get<float>();
            }
    }
    if (r.error) return *r.error;
    if (scene.meshPath.empty()) return inputError(path, "the scene names no mesh", "mesh");
    if (scene.width <= 0 || scene.height <= 0 || scene.width > 16384 || scene.height > 16384)
        return inputError(path, "size must be 1..16384 pixels per side", "size");
    return scene;
}

glm::vec3 defaultLightPosition(const Camera& camera) {
    const glm::vec3 eye = cameraEye(camera);
    const glm::vec3 forward = glm::normalize(camera.target - eye);
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
    const glm::vec3 up = glm::cross(right, forward);
    const float distance = glm::length(camera.target - eye);
    return camera.target + 1.5f * distance * glm::normalize(-forward - 0.6f * right + 0.8f * up);
}

Result<LoadedScene> loadScene(const SceneDescription& description, const SceneNeeds& needs) {
    LoadedScene scene;
    scene.description = description;
    Result<Mesh> mesh = readMesh(description.meshPath);
    if (!mesh) return mesh.error();
    scene.mesh = std::move(*mesh);
    if (!scene.mesh.hasNormals()) {
        scene.mesh.normals = computeVertexNormals(scene.mesh);
        scene.normalsComputed = true;
        scene.warnings.push_back(fmt::format("'{}' has no normals: computed area-weighted vertex "
                                             "normals",
                                             description.meshPath));
    }
    if (needs.uvs && !scene.mesh.hasUvs())
        return inputError(
            description.meshPath,
            fmt::format("technique '{}' needs UVs and the mesh has none", description.technique));
    for (MapSlot slot : needs.maps)
        if (description.mapPaths[int(slot)].empty()) {
            return usageError(fmt::format("technique '{}' needs a {} map (--{})",
                                          description.technique, mapSlotName(slot),
                                          mapSlotName(slot)));
        }
    for (int s = 0; s < kMapSlotCount; ++s) {
        const std::string& path = description.mapPaths[s];
        if (path.empty()) continue;
        const bool color = MapSlot(s) == MapSlot::kAlbedo;
        Result<LoadedImage> image =
            readImage(path, color ? ColorSpace::kSrgb : ColorSpace::kLinear);
        if (!image) return image.error();
        if (MapSlot(s) == MapSlot::kNormal) {
            if (image->image.channels() < 3)
                return inputError(path, fmt::format("a normal map needs 3 channels, this has {}",
                                                    image->image.channels()));
            std::string tag = image->info.colorSpaceTag;
            std::transform(tag.begin(), tag.end(), tag.begin(), ::tolower);
            if (tag.find("srgb") != std::string::npos)
                scene.warnings.push_back(fmt::format(
                    "normal map '{}' is tagged sRGB; normal maps are linear data: read as linear",
                    path));
            // A map meso wrote says what it is; others are guessed from their content texels.
            if (const std::optional<NormalMapKind> stated = statedNormalMapKind(*image)) {
                if (*stated != NormalMapKind::kTangentSpace)
                    scene.warnings.push_back(
                        fmt::format("'{}' is not a tangent-space normal map (its metadata says {})",
                                    path, toString(*stated)));
            } else if (const NormalMapGuess guess = guessNormalMap(image->image);
                       guess.kind != NormalMapKind::kTangentSpace) {
                scene.warnings.push_back(fmt::format(
                    "'{}' does not look like a tangent-space normal map ({}; {:.0f}% unit vectors)",
                    path, toString(guess.kind), 100 * guess.unitShare));
            }
        }
        if (!image->info.blockFormat.empty()) {
            Result<BlockTexture> blocks = readBlockTexture(path);
            if (!blocks) return blocks.error();
            Result<BlockTexture> flipped = flippedForUpload(*blocks, path);
            if (flipped)
                scene.blockMaps[s] = std::move(*flipped);
            else
                scene.warnings.push_back(flipped.error().message() +
                                         ": uploading its decoded texels instead");
        }
        scene.maps[s] = std::move(image->image);
    }
    scene.description.camera =
        frameMesh(description.camera, scene.mesh, description.cameraTargetSet);
    const glm::vec3 target = scene.description.camera.target;
    float radius = 0;
    for (const glm::vec3& p : scene.mesh.positions)
        radius = std::max(radius, glm::length(p - target));
    scene.radius = std::max(radius, 1e-6f);
    if (!scene.description.light.placed)
        scene.description.light.positionWorld = defaultLightPosition(scene.description.camera);
    if (needs.tangents) MESO_TRY(ensureTangents(scene));
    return scene;
}

Status ensureTangents(LoadedScene& scene) {
    if (scene.mesh.hasTangents()) return {};
    Result<Mesh> withFrames =
        withTangents(scene.mesh, TangentMethod::kMikkTSpace, 0, scene.description.meshPath);
    if (!withFrames) return withFrames.error();
    scene.mesh = std::move(*withFrames);
    return {};
}

} // namespace meso::render
