// Scene files: the JSON form of a render (meso render --scene), read into a SceneDescription
// without loading anything it names. Apart from scene.cpp, which loads the meshes and maps,
// so that tools which only read scene files (the fuzz target) need none of the renderer.
#include <meso/render/scene.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>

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
    std::ifstream in(path, std::ios::binary);
    if (!in) return inputError(path, "cannot open scene file");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return parseSceneJson(text, path);
}

Result<SceneDescription> parseSceneJson(std::string_view text, const std::string& path) {
    json root = json::parse(text, nullptr, false);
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

} // namespace meso::render
