// Statistics of a mesh's UV layout for `meso info` and the baker's warnings: how much of the
// unit UV square the triangles cover, how much is covered more than once (overlap), and which
// triangles have zero area in 3D or in UV.
#pragma once

#include <meso/mesh/mesh.h>

namespace meso {

struct UvStats {
    double coveredShare = 0;    // share of the unit square covered by at least one triangle
    double overlappedShare = 0; // share covered by two or more triangles
    double outsideShare = 0;    // share of UV area (of all triangles) outside [0, 1]²
    size_t zeroUvAreaTriangles = 0;
};

// Rasterizes the UV triangles of set `uvSet` into a resolution² grid (texel centres).
UvStats computeUvStats(const Mesh& mesh, int uvSet, int resolution = 1024);

// Triangles whose 3D area is zero (or below 1e-12 of the bounds' squared diagonal).
size_t countZeroAreaTriangles(const Mesh& mesh);

} // namespace meso
