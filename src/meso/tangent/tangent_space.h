// Tangent frames for normal mapping. The default, MikkTSpace, is the industry's contract (glTF
// 2.0 requires it for meshes without tangents): a map baked with these frames decodes correctly
// in any MikkTSpace renderer. The lecture method builds frames from first principles.
//
// Output convention (MikkTSpace, glTF): per corner, xyz = tangent, w = ±1 handedness, and the
// renderer rebuilds bitangent = w · cross(N, T) per pixel from unnormalized interpolated N, T.
#pragma once

#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <glm/glm.hpp>

#include <span>
#include <vector>

namespace meso {

enum class TangentMethod {
    kMikkTSpace, // Mikkelsen 2008, bit-compatible with the reference implementation
    kLecture,    // per-triangle 2×2 solve, Gram–Schmidt, per-vertex average, handedness
};

// A mesh seen per corner: triangle t has corners 3t, 3t+1, 3t+2 addressing the arrays through
// `indices`. normals and uvs have one entry per vertex, like positions.
struct TangentMeshView {
    std::span<const glm::vec3> positions;
    std::span<const glm::vec3> normals;
    std::span<const glm::vec2> uvs;
    std::span<const uint32_t> indices;
};

// Per-corner tangents (3 · triangleCount entries). Errors (as Result): no UVs for MikkTSpace
// (with a hint to use the lecture method), NaN normals or UVs. Degenerate triangles get their
// neighbours' frames; nothing returned is ever NaN.
Result<std::vector<glm::vec4>> computeCornerTangents(const TangentMeshView& mesh,
                                                     TangentMethod method);

// `mesh` with per-vertex tangents: computes per-corner tangents from UV set `uvSet` and
// re-indexes, welding corners only where position, normal, every UV set and the tangent are
// all bit-identical. Computes normals first if the mesh has none. `path` names the mesh in
// errors.
Result<Mesh> withTangents(const Mesh& mesh, TangentMethod method, int uvSet = 0,
                          const std::string& path = {});

} // namespace meso
