// Tangent frames for normal mapping. The default, MikkTSpace, is the industry's contract (glTF
// 2.0 requires it for meshes without tangents): a map baked with these frames decodes correctly
// in any MikkTSpace renderer. Lengyel's method builds frames from first principles.
//
// Output convention (MikkTSpace, glTF): per corner, xyz = unit tangent, w = ±1 handedness, and
// the renderer rebuilds bitangent = w · cross(N, T) per pixel from unnormalized interpolated
// N, T. UVs are meso's v-up UVs (mesh/mesh.h), which is what MikkTSpace expects: on a plane
// with u along +x, v along +y and N = +z, T = +x and w = +1.
#pragma once

#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace meso {

enum class TangentMethod {
    kMikkTSpace, // Mikkelsen 2008, the reference implementation's results
                 // (tangent/mikk_tangent_frames.h)
    kLengyel,    // per-triangle 2×2 solve, Gram–Schmidt, per-vertex average, handedness
};

// "mikktspace" / "lengyel".
const char* toString(TangentMethod method);

// A mesh seen per corner. Face f has faceSizes[f] corners (3 or 4; an empty faceSizes means
// every face is a triangle), stored consecutively in `indices`, which address positions,
// normals and uvs (one entry per vertex each). uvs may be empty (see computeCornerTangents).
struct TangentMeshView {
    std::span<const glm::vec3> positions;
    std::span<const glm::vec3> normals;
    std::span<const glm::vec2> uvs;
    std::span<const uint32_t> indices;
    std::span<const uint8_t> faceSizes;
};

// Per-corner tangents, one per entry of mesh.indices, in the same order. Normals are
// normalized first (MikkTSpace assumes unit normals).
//
// Errors (as Result, file left empty; withTangents fills it in): no UVs for MikkTSpace (with a
// hint to use --method lengyel or add UVs), a NaN or infinite position, normal or UV, a
// zero-length normal. Lengyel's method without UVs uses the fallback frame
// (lengyelFallbackTangent) at every corner; callers should warn. Degenerate triangles get
// their neighbours' frames (see the methods' headers); nothing returned is ever NaN.
// Programmer errors (MESO_CHECK): indices out of range, a normals array of the wrong length,
// a face size other than 3 or 4, faceSizes not summing to indices.size().
Result<std::vector<glm::vec4>> computeCornerTangents(const TangentMeshView& mesh,
                                                     TangentMethod method);

// `mesh` with per-vertex tangents: computes per-corner tangents from UV set `uvSet` and
// re-indexes (weldTangentCorners), so a vertex is split only where its corners' tangents
// differ. Computes area-weighted normals first if the mesh has none, and replaces zero-length
// normals by the area-weighted normal of the vertex (the returned mesh carries the normals
// the tangents were built with). `path` names the mesh in errors: a UV set that does not exist
// (an error for both methods, unless the mesh has no UV sets at all and the method is
// lengyel), NaN attributes, no UVs for MikkTSpace.
Result<Mesh> withTangents(const Mesh& mesh, TangentMethod method, int uvSet = 0,
                          const std::string& path = {});

// Re-indexing: the mesh whose vertex for corner c carries every attribute of vertex
// mesh.indices[c] plus cornerTangents[c]. Corners of one original vertex share an output
// vertex exactly when their tangents are bit-identical; vertices appear in order of first use
// and triangles keep their order. Requires cornerTangents.size() == mesh.indices.size().
Mesh weldTangentCorners(const Mesh& mesh, std::span<const glm::vec4> cornerTangents);

} // namespace meso
