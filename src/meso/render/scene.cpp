#include <meso/render/scene.h>

#include <meso/io/image/image_io.h>
#include <meso/io/mesh/mesh_io.h>
#include <meso/io/image/normal_map_file.h>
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
        // bc6h blocks cannot be flipped for the upload: its decoded half floats are uploaded.
        const std::optional<BlockFormat> blockFormat = parseBlockFormat(image->info.blockFormat);
        if (blockFormat && !isHdrFormat(*blockFormat)) {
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
