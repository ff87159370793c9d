#include "render_options.h"

#include "command.h"

#include <meso/render/technique_registry.h>

#include <fmt/format.h>

#include <cstdio>

namespace meso::cli {

namespace {

Result<glm::vec3> parseVec3(const std::string& flag, const std::string& text) {
    glm::vec3 v;
    char extra = 0;
    if (std::sscanf(text.c_str(), "%f,%f,%f%c", &v.x, &v.y, &v.z, &extra) != 3) {
        return usageError(fmt::format("{}: expected x,y,z, got '{}'", flag, text));
    }
    return v;
}

} // namespace

std::vector<std::string> oldTechniqueNames() {
    std::vector<std::string> names;
    for (const render::TechniqueRename& r : render::techniqueRenames()) names.push_back(r.oldName);
    return names;
}

std::string currentTechniqueNameWithNotice(const std::string& name) {
    std::string notice;
    const std::string current = render::currentTechniqueName(name, &notice);
    if (!notice.empty()) warn(notice);
    return current;
}

void addSceneFlags(CLI::App& sub, SceneFlags& f) {
    sub.add_option("--scene", f.sceneFile, "JSON scene file (flags given as well override it)");
    sub.add_option("--mesh", f.mesh, "mesh (.obj .ply .fbx .gltf .glb .stl)");
    sub.add_option("--albedo", f.albedo, "albedo map (sRGB colour)");
    sub.add_option("--normal", f.normal, "tangent-space normal map (linear, +Y green)");
    sub.add_option("--height", f.height, "height map in [0, 1] (linear)");
    sub.add_option("--gloss", f.gloss, "gloss map in [0, 1], scales the shininess");
    addChoice(sub, "-t,--technique", f.technique, render::techniqueNames(), "shading technique",
              oldTechniqueNames());
    sub.add_option("--param", f.parameters, "technique parameter name=value (repeatable)");
    sub.add_option("--size", f.size, "image size WIDTHxHEIGHT in pixels")->capture_default_str();
    sub.add_option("--samples", f.samples, "MSAA samples (1: none)")->check(CLI::Range(1, 32));
    sub.add_option("--target", f.target, "camera target x,y,z (default: the mesh's centre)");
    sub.add_option("--yaw", f.yaw, "orbit yaw in degrees (0: from +z)")->capture_default_str();
    sub.add_option("--pitch", f.pitch, "orbit pitch in degrees")->capture_default_str();
    sub.add_option("--distance", f.distance, "orbit distance (0: frame the mesh)");
    sub.add_option("--fov", f.fov, "vertical field of view in degrees")->capture_default_str();
    sub.add_option("--eye", f.eye, "look-at camera: eye x,y,z (instead of the orbit)");
    sub.add_option("--up", f.up, "look-at camera: up x,y,z");
    sub.add_option("--light", f.light,
                   "point light position x,y,z, world space (default: "
                   "above left of the camera)");
    sub.add_option("--light-color", f.lightColor, "light colour r,g,b (linear)");
    sub.add_option("--light-intensity", f.lightIntensity, "light intensity")->capture_default_str();
    sub.add_option("--attenuation", f.attenuation, "light attenuation c,l,q: 1/(c+l·d+q·d²)");
    sub.add_option("--albedo-color", f.albedoColor, "albedo r,g,b (linear), times the map");
    sub.add_option("--specular", f.specular, "specular colour r,g,b (linear)");
    sub.add_option("--ambient", f.ambient, "ambient share of albedo")->capture_default_str();
    sub.add_option("--shininess", f.shininess, "specular exponent")->capture_default_str();
    sub.add_option("--height-scale", f.heightScale, "bump strength: mesh units per height unit")
        ->capture_default_str();
    addChoice(sub, "--specular-model", f.specularModel, {"blinn-phong", "phong"},
              "specular lobe: N·H (Blinn-Phong) or R·V (Phong)");
    sub.add_option("--background", f.background, "background r,g,b (linear)");
}

Result<render::SceneDescription> buildSceneDescription(const CLI::App& sub, const SceneFlags& f) {
    render::SceneDescription d;
    if (!f.sceneFile.empty()) {
        Result<render::SceneDescription> file = render::readSceneFile(f.sceneFile);
        if (!file) return file.error();
        d = std::move(*file);
    }
    auto given = [&sub](const char* name) { return sub.count(name) > 0; };
    if (given("--mesh")) d.meshPath = f.mesh;
    if (given("--albedo")) d.mapPaths[int(render::MapSlot::kAlbedo)] = f.albedo;
    if (given("--normal")) d.mapPaths[int(render::MapSlot::kNormal)] = f.normal;
    if (given("--height")) d.mapPaths[int(render::MapSlot::kHeight)] = f.height;
    if (given("--gloss")) d.mapPaths[int(render::MapSlot::kGloss)] = f.gloss;
    if (given("--technique") || f.sceneFile.empty()) d.technique = f.technique;
    d.technique = currentTechniqueNameWithNotice(d.technique);
    for (const std::string& p : f.parameters) {
        const size_t eq = p.find('=');
        float value = 0;
        char extra = 0;
        if (eq == std::string::npos ||
            std::sscanf(p.c_str() + eq + 1, "%f%c", &value, &extra) != 1) {
            return usageError(fmt::format("--param: expected name=value, got '{}'", p));
        }
        d.parameters[p.substr(0, eq)] = value;
    }
    if (given("--size") || f.sceneFile.empty()) {
        char extra = 0;
        if (std::sscanf(f.size.c_str(), "%dx%d%c", &d.width, &d.height, &extra) != 2 ||
            d.width <= 0 || d.height <= 0 || d.width > 16384 || d.height > 16384) {
            return usageError(
                fmt::format("--size: expected WIDTHxHEIGHT (1..16384), got '{}'", f.size));
        }
    }
    if (given("--samples")) d.samples = f.samples;
    auto vec = [&](const char* flag, const std::string& text, glm::vec3& out) -> Status {
        if (!given(flag)) return {};
        Result<glm::vec3> v = parseVec3(flag, text);
        if (!v) return v.error();
        out = *v;
        return {};
    };
    MESO_TRY(vec("--target", f.target, d.camera.target));
    if (given("--target")) d.cameraTargetSet = true;
    if (given("--yaw")) d.camera.yawDegrees = f.yaw;
    if (given("--pitch")) d.camera.pitchDegrees = f.pitch;
    if (given("--distance")) d.camera.distance = f.distance;
    if (given("--fov")) d.camera.fovYDegrees = f.fov;
    MESO_TRY(vec("--eye", f.eye, d.camera.eye));
    if (given("--eye")) d.camera.lookAt = true;
    MESO_TRY(vec("--up", f.up, d.camera.up));
    MESO_TRY(vec("--light", f.light, d.light.positionWorld));
    if (given("--light")) d.light.placed = true;
    MESO_TRY(vec("--light-color", f.lightColor, d.light.color));
    if (given("--light-intensity")) d.light.intensity = f.lightIntensity;
    MESO_TRY(vec("--attenuation", f.attenuation, d.light.attenuation));
    MESO_TRY(vec("--albedo-color", f.albedoColor, d.material.albedo));
    MESO_TRY(vec("--specular", f.specular, d.material.specular));
    if (given("--ambient")) d.material.ambient = f.ambient;
    if (given("--shininess")) d.material.shininess = f.shininess;
    if (given("--height-scale")) d.material.heightScale = f.heightScale;
    if (given("--specular-model")) d.material.phongSpecular = f.specularModel == "phong";
    MESO_TRY(vec("--background", f.background, d.background));
    if (d.meshPath.empty()) {
        return usageError("no mesh: give --mesh or a --scene file that names one");
    }
    return d;
}

std::vector<std::string> sceneInputs(const render::SceneDescription& scene) {
    std::vector<std::string> inputs = {scene.meshPath};
    for (const std::string& m : scene.mapPaths)
        if (!m.empty()) inputs.push_back(m);
    return inputs;
}

} // namespace meso::cli
