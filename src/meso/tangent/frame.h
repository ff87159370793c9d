// The tangent frame as a renderer rebuilds it per pixel, on the CPU: the baker encodes normals
// with exactly the frame that meso's shaders (and any MikkTSpace renderer) decode them with.
//
// MikkTSpace's decoding contract: with N and T the interpolated vertex normal and tangent,
// *not* renormalized, and B = w · cross(N, T) (per pixel) or the interpolated per-vertex
// bitangent (per vertex), a tangent-space normal n maps to normalize(n.x·T + n.y·B + n.z·N).
#pragma once

#include <glm/glm.hpp>

namespace meso {

enum class BitangentMode {
    kPerPixel,  // B = w · cross(N, T) from the interpolated N and T (meso's and glTF's default)
    kPerVertex, // B = interpolated per-vertex w · cross(N_v, T_v)
};

struct SurfaceFrame {
    glm::vec3 normal;    // interpolated, unnormalized
    glm::vec3 tangent;   // interpolated, unnormalized
    float sign = 1.0f;   // handedness w
    glm::vec3 bitangent; // used in kPerVertex mode: interpolated w · cross(N_v, T_v)
};

// Tangent-space normal (z up, +Y green = OpenGL convention) to a unit object-space normal.
glm::vec3 tangentToObject(const glm::vec3& normalTangentSpace, const SurfaceFrame& frame,
                          BitangentMode mode = BitangentMode::kPerPixel);

// The exact inverse: the unit tangent-space normal n with tangentToObject(n) = normalObject.
// The frame need not be orthonormal, so this solves the 3×3 system rather than transposing.
glm::vec3 objectToTangent(const glm::vec3& normalObjectSpace, const SurfaceFrame& frame,
                          BitangentMode mode = BitangentMode::kPerPixel);

} // namespace meso
