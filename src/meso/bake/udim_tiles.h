// UDIM tiles (1001 + u + 10·v): which tile a triangle belongs to, which tiles a mesh uses, and
// the UVs a bake of one tile rasterizes.
#pragma once

#include <meso/mesh/mesh.h>

#include <glm/vec2.hpp>

#include <cstdint>
#include <vector>

namespace meso {

// The UDIM tile of a triangle's UV centroid (1001 + u + 10·v), or -1 when the centroid lies
// outside tiles 1001..2000 (u outside [0, 10) or v outside [0, 100)).
int udimTileOf(glm::vec2 a, glm::vec2 b, glm::vec2 c);
// The lower-left UV corner (u, v) of UDIM tile `tile` (1001..2000).
inline glm::vec2 udimTileOrigin(int tile) {
    return glm::vec2(float((tile - 1001) % 10), float((tile - 1001) / 10));
}
// The UDIM tiles the triangles of UV set `uvSet` fall in (sorted), and how many triangles fall
// in none.
struct UdimTiles {
    std::vector<int> tiles;
    size_t outsideTriangles = 0;
};
UdimTiles findUdimTiles(const Mesh& low, int uvSet);

// One UV per corner of UV set `uvSet`, as a bake rasterizes them. With a UDIM tile (>= 0) the
// tile's triangles are shifted into [0, 1]² and every other triangle collapses to a point
// outside it, which the rasterizer skips (zero area): a triangle that reaches over a tile
// border is baked into its centroid's tile only. Triangles flagged 0 in a non-empty
// `lowTriangles` collapse likewise.
std::vector<glm::vec2> bakeCornerUvs(const Mesh& low, int uvSet, int udimTile,
                                     const std::vector<uint8_t>& lowTriangles);

} // namespace meso
