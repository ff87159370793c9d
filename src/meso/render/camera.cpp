#include <meso/render/camera.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace meso::render {

glm::vec3 cameraEye(const Camera& camera) {
    if (camera.lookAt) return camera.eye;
    const float yaw = glm::radians(camera.yawDegrees);
    const float pitch = glm::radians(std::clamp(camera.pitchDegrees, -89.0f, 89.0f));
    const glm::vec3 direction(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                              std::cos(pitch) * std::cos(yaw));
    return camera.target + camera.distance * direction;
}

glm::mat4 viewMatrix(const Camera& camera) {
    const glm::vec3 up = camera.lookAt ? camera.up : glm::vec3(0, 1, 0);
    return glm::lookAt(cameraEye(camera), camera.target, up);
}

glm::mat4 projectionMatrix(const Camera& camera, float aspect, float sceneRadius) {
    const float distance = glm::length(cameraEye(camera) - camera.target);
    const float radius = std::max(sceneRadius, 1e-6f);
    const float farPlane = distance + 2.0f * radius;
    const float nearPlane = std::max(distance - 2.0f * radius, farPlane * 1e-3f);
    return glm::perspective(glm::radians(camera.fovYDegrees), aspect, nearPlane, farPlane);
}

Camera frameBounds(Camera camera, const Bounds& bounds, bool keepTarget) {
    const glm::vec3 centre = 0.5f * (bounds.min + bounds.max);
    const float radius = std::max(0.5f * glm::length(bounds.extent()), 1e-6f);
    if (!keepTarget) camera.target = centre;
    if (!camera.lookAt && camera.distance <= 0.0f) {
        const float halfFov = glm::radians(camera.fovYDegrees) * 0.5f;
        camera.distance = 1.1f * radius / std::sin(halfFov);
    }
    return camera;
}

} // namespace meso::render
