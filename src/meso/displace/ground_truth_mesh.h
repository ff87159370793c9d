// The ground truth of every inverse-displacement method: the height field as real geometry,
// one vertex per texel centre, displaced along the surface normal by the same height scale.
// Triangulated as two triangles per cell of height_field.h (corner texel centres), so its
// surface is the piecewise-linear interpolation of the texel heights, which differs from the
// bilinear surface the per-pixel methods intersect by at most a quarter of the height change
// across a cell's diagonal (zero on planar cells and along the cell edges).
#pragma once

#include <meso/core/result.h>
#include <meso/displace/height_field.h>
#include <meso/mesh/mesh.h>

#include <functional>

namespace meso {

// Where a height of h puts the surface, along the base surface's normal, in mesh units:
// (h - baseHeight) · heightScale. baseHeight = 1 puts the top of the layer on the base surface
// (the convention of the per-pixel methods, which look into the surface); baseHeight = 0 puts
// the bottom there (tessellation and shells, which extrude outwards).
struct Displacement {
    float heightScaleMeshUnits = 0.05f;
    float baseHeight = 1.0f;
};

// A base surface parameterized over uv in [0, 1]²: position and unit normal at uv.
struct ParametricSurface {
    std::function<glm::vec3(glm::vec2)> position;
    std::function<glm::vec3(glm::vec2)> normal;
};

// The plane z = 0 over [-size/2, size/2]² (uv (0, 0) at (-size/2, -size/2)), normal +z.
ParametricSurface planeSurface(float sizeMeshUnits);
// A cylinder of `radius` around the y axis over `angleRadians` of arc centred on +z, `length`
// long along y: curved in u, straight in v, outward normals, so silhouettes appear at the sides.
ParametricSurface cylinderSurface(float radius, float angleRadians, float length);

// The displaced grid: vertex (i, j) at texel (i, j)'s centre uv, moved along the base normal by
// the displacement of texel (i, j); `tiles` repeats of the map across uv (≥ 1, each tile
// width × height vertices, tiles² of them, with the seam texels shared by their neighbours).
// Normals are the displaced surface's (area-weighted); uvs are the base uvs times `tiles`.
// Errors: an empty height map or a non-positive height scale.
Result<Mesh> makeGroundTruthMesh(const HeightField& field, const ParametricSurface& surface,
                                 const Displacement& displacement, int tiles = 1);

// The undisplaced base mesh the per-pixel methods draw: a (cells + 1)² grid of the same surface,
// with normals, uvs (times `tiles`) and tangents along +u (w = +1, bitangent along +v).
Mesh makeBaseMesh(const ParametricSurface& surface, int cells, int tiles = 1);

} // namespace meso
