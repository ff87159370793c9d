// The tangent frame as a renderer rebuilds it per pixel, on the CPU: the baker encodes normals
// with exactly the frame that meso's shaders (and any MikkTSpace renderer) decode them with.
//
// MikkTSpace's decoding contract: with N and T the interpolated vertex normal and tangent,
// *not* renormalized, and B = w · cross(N, T) (per pixel) or the interpolated per-vertex
// bitangent (per vertex), a tangent-space normal n maps to normalize(n.x·T + n.y·B + n.z·N).
// Tangent-space normals are z up with +Y green (OpenGL convention); flip y for DirectX maps
// before calling.
#pragma once

#include <glm/glm.hpp>

#include <cmath>

namespace meso {

enum class BitangentMode {
    kPerPixel,  // B = w · cross(N, T) from the interpolated N and T (meso's and glTF's default)
    kPerVertex, // B = interpolated per-vertex w · cross(N_v, T_v)
};

struct SurfaceFrame {
    glm::vec3 normal{0.0f, 0.0f, 1.0f};  // interpolated, unnormalized
    glm::vec3 tangent{1.0f, 0.0f, 0.0f}; // interpolated, unnormalized
    float sign = 1.0f;                   // handedness w (only its sign is used)
    glm::vec3 bitangent{0.0f, 1.0f,
                        0.0f}; // used in kPerVertex mode: interpolated w·cross(N_v, T_v)
};

// Interpolates a frame at barycentric weights (b0, b1, b2) of a triangle's three corners: N, T
// and the per-vertex bitangent w_i · cross(N_i, T_i) are blended linearly and left
// unnormalized, as a rasterizer's varyings are; the sign is corner 0's (MikkTSpace gives the
// three corners of a healthy triangle the same sign).
SurfaceFrame interpolateFrame(const glm::vec3 normals[3], const glm::vec4 tangents[3],
                              const glm::vec3& barycentric);

// The bitangent the given mode uses: w · cross(N, T) or frame.bitangent.
glm::vec3 frameBitangent(const SurfaceFrame& frame, BitangentMode mode);

// Tangent-space normal (z up, +Y green = OpenGL convention) to a unit object-space normal:
// normalize(n.x·T + n.y·B + n.z·N). A result of zero length (a degenerate frame) gives the
// normalized frame normal, or +Z if that is zero too; never NaN.
glm::vec3 tangentToObject(const glm::vec3& normalTangentSpace, const SurfaceFrame& frame,
                          BitangentMode mode = BitangentMode::kPerPixel);

// The exact inverse: the unit tangent-space normal n with tangentToObject(n) = normalObject
// (for a unit normalObject). The frame need not be orthonormal, so this solves the 3×3 system
// [T B N]·n = normalObject rather than transposing. A singular frame (|det| below 1e-12 of the
// product of the column lengths) falls back to projecting onto the Gram–Schmidt orthonormalized
// frame; never NaN (+Z when even that is degenerate).
glm::vec3 objectToTangent(const glm::vec3& normalObjectSpace, const SurfaceFrame& frame,
                          BitangentMode mode = BitangentMode::kPerPixel);

// objectToTangent in single precision, for loops over millions of texels: Cramer's rule without
// the division by the determinant (the result is normalized, so only its sign matters). Frames
// with |det| at or below 1e-6 of the product of the column lengths, and inputs that give a zero
// vector, take objectToTangent's double-precision path. Agrees with objectToTangent within a few
// float rounding steps (about 1e-6 in each component for unit input).
inline glm::vec3 objectToTangentFast(const glm::vec3& normalObjectSpace, const SurfaceFrame& frame,
                                     BitangentMode mode = BitangentMode::kPerPixel) {
    const glm::vec3& t = frame.tangent;
    const glm::vec3& n = frame.normal;
    const glm::vec3 b = frameBitangent(frame, mode);
    const glm::vec3 bn = glm::cross(b, n), nt = glm::cross(n, t), tb = glm::cross(t, b);
    const float det = glm::dot(t, bn);
    const glm::vec3 x(glm::dot(normalObjectSpace, bn), glm::dot(normalObjectSpace, nt),
                      glm::dot(normalObjectSpace, tb));
    const float length2 = glm::dot(x, x);
    const float scale2 = glm::dot(t, t) * glm::dot(b, b) * glm::dot(n, n);
    // Squared test, 1e-6 on |det|: the double path keeps the frames this one cannot hold.
    if (!(det * det > 1e-12f * scale2) || !(length2 > 0.0f) || !(length2 < 1e30f))
        return objectToTangent(normalObjectSpace, frame, mode);
    return x * ((det < 0.0f ? -1.0f : 1.0f) / std::sqrt(length2));
}

} // namespace meso
