// The scene flags `meso render` and `meso view` share: mesh, maps, technique and its
// parameters, camera, light and material, or a JSON scene file that the flags then override.
#pragma once

#include <meso/render/scene.h>

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace meso::cli {

struct SceneFlags {
    std::string sceneFile;
    std::string mesh, albedo, normal, height, gloss;
    std::string technique = "phong";
    std::vector<std::string> parameters; // name=value
    std::string size = "1280x720";
    int samples = 1;
    std::string target, eye, up, light, lightColor, attenuation, albedoColor, specular, background;
    float yaw = 30, pitch = 20, distance = 0, fov = 40;
    float lightIntensity = 1, ambient = 0.05f, shininess = 48, heightScale = 0.05f;
    std::string specularModel = "blinn-phong";
};

// Adds the flags to `sub`.
void addSceneFlags(CLI::App& sub, SceneFlags& flags);

// The old technique names `--technique` and `--compare` still accept (technique_registry.h).
std::vector<std::string> oldTechniqueNames();

// `name` under its current name; an old name gets a one-line notice on stderr.
std::string currentTechniqueNameWithNotice(const std::string& name);

// The scene: the --scene file if given, with every flag the user set applied over it. An old
// technique name is replaced by its current one, with a notice.
// Errors (kUsage): malformed vectors ("--light: expected x,y,z"), a bad size; (kInput) the
// scene file's own errors.
Result<render::SceneDescription> buildSceneDescription(const CLI::App& sub,
                                                       const SceneFlags& flags);

// The files a scene reads (mesh and maps), for checkOutputs.
std::vector<std::string> sceneInputs(const render::SceneDescription& scene);

} // namespace meso::cli
