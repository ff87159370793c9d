// UV seams: the mesh edges where the UV layout is cut. Two triangles that share an edge in
// space (the same two positions) but not in UV space (different UVs at either end) meet at a
// seam; an edge only one triangle uses is an open boundary and counts too.
#pragma once

#include <meso/mesh/mesh.h>

#include <cstdint>
#include <vector>

namespace meso::render {

// Pairs of vertex indices, one pair per seam edge (edges keyed by bit-identical positions).
// A mesh without UV set `uvSet` has no seams (empty result).
std::vector<uint32_t> uvSeamEdges(const Mesh& mesh, int uvSet = 0);

} // namespace meso::render
