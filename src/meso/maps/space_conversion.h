// Object-space ↔ tangent-space normal maps for a mesh (what handplane does for engines): each
// texel finds the mesh triangle its centre lies in, in UV space, and the barycentrics there;
// the MikkTSpace frame interpolated at that point (tangent/frame.h: unnormalized N and T,
// B = w · cross(N, T) per pixel) maps a tangent-space normal to object space and back
// (frame.h's tangentToObject / objectToTangent, an exact inverse pair).
//
// Texel (x, y) of a W × H map has its centre at uv = ((x + 0.5)/W, 1 − (y + 0.5)/H) (mesh.h).
// Where UV triangles overlap, the first triangle in index order owns the texel; texels no
// triangle covers have no frame to convert with and get +Z in either output (the flat
// tangent-space normal; the caller reports the coverage). Tangent-space normals here are OpenGL
// (+Y up); flip green before or after for DirectX maps.
#pragma once

#include <meso/core/image.h>
#include <meso/mesh/mesh.h>
#include <meso/tangent/frame.h>

#include <cstdint>
#include <vector>

namespace meso {

// Which triangle covers each texel's centre, and where.
struct TexelCoverage {
    int width = 0, height = 0;
    std::vector<int32_t> triangle;      // per texel, row-major; −1 where no triangle covers it
    std::vector<glm::vec3> barycentric; // per texel, weights of the triangle's three corners
    size_t coveredCount() const;
};

// Rasterizes UV set `uvSet` of `mesh` (texel centres inside or on a triangle's edge).
// Triangles with zero UV area cover nothing. Deterministic.
TexelCoverage rasterizeUvTexels(const Mesh& mesh, int uvSet, int width, int height);

// The frame at a covered texel (mesh must have normals and tangents, e.g. from withTangents).
SurfaceFrame texelFrame(const Mesh& mesh, const TexelCoverage& coverage, size_t texel);

// Decoded unit normals (three channels) from one space to the other, texel by texel. `mesh`
// must have normals and tangents; `coverage` must match the map's size.
Image objectToTangentSpace(const Image& objectNormals, const Mesh& mesh,
                           const TexelCoverage& coverage,
                           BitangentMode mode = BitangentMode::kPerPixel);
Image tangentToObjectSpace(const Image& tangentNormals, const Mesh& mesh,
                           const TexelCoverage& coverage,
                           BitangentMode mode = BitangentMode::kPerPixel);

} // namespace meso
