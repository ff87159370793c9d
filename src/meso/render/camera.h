// The camera: an orbit around a target (yaw, pitch, distance; what `meso view`'s mouse drives)
// or an explicit look-at. Right-handed world space, y up; yaw 0 and pitch 0 look from +z
// towards -z, positive yaw turns the eye towards +x, positive pitch raises it.
#pragma once

#include <meso/mesh/mesh.h>

#include <glm/glm.hpp>

namespace meso::render {

struct Camera {
    bool lookAt = false;        // false: orbit (target, yaw, pitch, distance); true: eye/target/up
    glm::vec3 target{0.0f};     // world space
    float yawDegrees = 30.0f;   // orbit only
    float pitchDegrees = 20.0f; // orbit only, clamped to ±89
    float distance = 0.0f;      // orbit only, world units; 0: frame the mesh (frameBounds)
    glm::vec3 eye{0.0f, 0.0f, 3.0f}; // look-at only
    glm::vec3 up{0.0f, 1.0f, 0.0f};  // look-at only
    float fovYDegrees = 40.0f;       // vertical field of view
};

// The eye position in world space.
glm::vec3 cameraEye(const Camera& camera);
// World → camera.
glm::mat4 viewMatrix(const Camera& camera);
// Camera → clip (OpenGL depth range [-1, 1]); near and far are derived from the distance to
// the target and `sceneRadius` so that a sphere of that radius about the target is never clipped.
glm::mat4 projectionMatrix(const Camera& camera, float aspect, float sceneRadius);

// An orbit camera that keeps yaw, pitch and fov but targets the centre of `bounds` (unless
// `keepTarget`) and, if its distance is 0, backs off until the bounding sphere fills the view.
Camera frameBounds(Camera camera, const Bounds& bounds, bool keepTarget);

} // namespace meso::render
