// Texel sampling of a mesh's UV atlas: which triangle, and where in it, every texel (or every
// stratified sub-texel point) of a W × H target lies. The baker turns each sample into a ray.
//
// Conventions: texel space has its origin at the image's top-left corner, x right, y down, one
// unit per texel, so texel (x, y) covers [x, x+1] × [y, y+1] and uv = (px / W, 1 - py / H)
// (mesh.h's v-up UVs). A texel is covered when any triangle overlaps its square (conservative
// rasterization, so seams have no holes). Each sample point of a covered texel takes the
// triangle that contains it; a point outside every triangle (in a texel that edges only partly
// cover) is moved to the nearest point of the nearest overlapping triangle, so every sample lies
// inside a triangle. Ties (points on shared edges) go to the lowest triangle index.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace meso {

struct TexelSample {
    int x = 0, y = 0;      // texel
    uint32_t triangle = 0; // triangle index into the mesh
    glm::vec3 barycentric; // weights of the triangle's corners 3t, 3t+1, 3t+2 (sum 1, each >= 0)
};

class UvRasterizer {
public:
    // `cornerUvs` holds one UV per corner (3 per triangle). Zero-area UV triangles are skipped.
    // `samplesPerTexel` must be a perfect square k² (1, 4, 9, 16, ...): a k × k grid of cell
    // centres inside each texel.
    UvRasterizer(std::span<const glm::vec2> cornerUvs, int width, int height, int samplesPerTexel);

    int width() const { return mWidth; }
    int height() const { return mHeight; }
    int samplesPerTexel() const { return mGrid * mGrid; }

    // The target is cut into square tiles of kTileSize texels, processed independently.
    static constexpr int kTileSize = 32;
    size_t tileCount() const { return mBins.size(); }

    // Appends the samples of tile `tile` to `out` (cleared first), texel by texel, each covered
    // texel's samples contiguous in sub-grid row order. Texels are grouped by the triangle of
    // their first sample, in increasing triangle index, and in row order within a group, so
    // that consecutive samples (a ray packet) mostly share one triangle. Thread-safe.
    // A sample inside several triangles (overlapping UVs) takes the lowest triangle index.
    void sampleTile(size_t tile, std::vector<TexelSample>& out) const;

private:
    static constexpr uint32_t kNoTriangle = ~0u;
    struct Plane {
        glm::vec3 w0, w1; // barycentric weights of corners 0 and 1: w = dot(xyz, (x, y, 1))
    };
    std::vector<glm::vec2> mCorners; // corner positions in texel space
    std::vector<Plane> mPlanes;      // per triangle
    std::vector<std::vector<uint32_t>> mBins;
    int mWidth, mHeight, mGrid, mTilesX;
};

} // namespace meso
