// The textbook tangent frame (Lengyel, "Computing Tangent Space Basis Vectors for an Arbitrary
// Mesh", 2001; the construction taught in most graphics courses): per triangle solve
//     [e1 e2] = [T B] · [[Δu1 Δu2], [Δv1 Δv2]]
// for T = ∂P/∂u and B = ∂P/∂v, make both orthogonal to the vertex normal (Gram–Schmidt), sum
// them over the triangles sharing the vertex, and read the handedness w from (T, B, N).
#pragma once

#include <meso/tangent/tangent_space.h>

#include <glm/glm.hpp>

#include <vector>

namespace meso {

// Per-corner Lengyel tangents (same order as mesh.indices; quads split 0-1-2, 0-2-3). The
// view's normals must be unit and finite, its UVs finite (computeCornerTangents checks).
//
// Per triangle with UV determinant d = Δu1·Δv2 − Δu2·Δv1: T = (Δv2·e1 − Δv1·e2) / d,
// B = (Δu1·e2 − Δu2·e1) / d. At each corner, with the vertex normal N: T' = T − (N·T)N,
// B' = B − (N·B)N − (T'·B)T'/|T'|². Corners are summed per vertex *and* UV orientation (sign of
// d), so a mirrored island never averages with its mirror image and gets w = −1 exactly.
// Output: xyz = normalize(ΣT'), w = sign((N × T)·ΣB'), so (T, w·(N × T), N) is orthonormal.
//
// Edge cases: triangles with zero UV determinant, zero area, or T' = 0 contribute nothing; a
// corner whose sums stay zero, and every corner when the view has no UVs, gets
// lengyelFallbackTangent(N) with w = +1.
std::vector<glm::vec4> lengyelTangents(const TangentMeshView& mesh);

// The frame of last resort for a unit normal N: the coordinate axis least aligned with N
// (never colinear with it), a = e_i with |N_i| smallest, gives T = normalize((N × a) × N),
// a unit vector orthogonal to N. Deterministic and continuous wherever the chosen axis does
// not change.
glm::vec3 lengyelFallbackTangent(const glm::vec3& normal);

} // namespace meso
