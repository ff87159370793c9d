// Ray reach measured from the meshes, for bakes that give no distance: how far the high surface
// lies outside and inside the low one. Points spread over the high surface by area (a fixed
// low-discrepancy sequence, so the result is the same on every run and thread count) each find
// their closest point on the low surface (an Embree point query); the distance to it, signed
// by the low's interpolated normal there, is the point's depth along that normal. The front
// reach is a high quantile of the depths outside, the back reach of those inside, each grown by
// a margin. Measuring against the nearest low surface, not along rays, keeps the two sides of a
// thin slab apart: the points of the top face measure against the top face.
#pragma once

#include <meso/mesh/mesh.h>

#include <cstdint>
#include <span>

namespace meso {

struct CageDistanceOptions {
    int samples = 16384;     // points on the high surface
    double quantile = 0.999; // of the depths outside (front) and inside (back)
    // The quantile × this ... (a ray that leans at a rounded 90° corner needs up to 1.44 × the
    // depth a closest point gives: r(1 − 1/√3) against r(1 − 1/√2) of the radius r)
    float marginScale = 1.5f;
    float marginShare = 2e-3f; // ... + this share of the low part's bounding-box diagonal
    float capShare = 0.25f;    // at most this share of the low part's diagonal
};

struct CageDistances {
    float frontMeshUnits = 0; // depth outside the low surface, along its normal
    float backMeshUnits = 0;  // depth inside
    float outsideQuantileMeshUnits = 0, insideQuantileMeshUnits = 0; // before the margin
    bool capped = false; // a reach was cut to capShare of the diagonal
    size_t samples = 0;  // points measured (0: an empty high or low part)
};

// Measures the reach of the low triangles flagged in `lowTriangles` (empty: all) against the
// whole of `high`. `low` needs positions and normals (face normals where it has none). An empty
// high mesh or no flagged triangle gives the margin alone.
CageDistances measureCageDistances(const Mesh& low, std::span<const uint8_t> lowTriangles,
                                   const Mesh& high, const CageDistanceOptions& options = {});
// The same over the high triangles whose index rows (3 per triangle, into high.positions) are
// `highRows`: a range scene's (RayScene::indexRows), as a mesh of those triangles alone.
CageDistances measureCageDistances(const Mesh& low, std::span<const uint8_t> lowTriangles,
                                   const Mesh& high, std::span<const uint32_t> highRows,
                                   const CageDistanceOptions& options = {});

} // namespace meso
