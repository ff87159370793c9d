// Conservative UV rasterization for baking. Coverage uses the separating-axis test of the texel
// square against the triangle (Akenine-Möller, "Fast 3D Triangle-Box Overlap Testing", 2001,
// reduced to 2D: the box axes and the three edge normals); the nearest point of a triangle to
// an outside sample follows Ericson, "Real-Time Collision Detection", 2005, §5.1.5.
#include <meso/bake/texel_sampler.h>

#include <meso/core/check.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace meso {

namespace {

float cross2(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

// True if the triangle and the square [lo, lo + 1]² share area (touching does not count).
bool overlapsTexel(const glm::vec2* p, glm::vec2 lo) {
    const glm::vec2 hi = lo + glm::vec2(1.0f);
    const glm::vec2 tmin = glm::min(p[0], glm::min(p[1], p[2]));
    const glm::vec2 tmax = glm::max(p[0], glm::max(p[1], p[2]));
    if (tmin.x >= hi.x || tmin.y >= hi.y || tmax.x <= lo.x || tmax.y <= lo.y) return false;
    const float orientation = cross2(p[1] - p[0], p[2] - p[0]) > 0 ? 1.0f : -1.0f;
    for (int e = 0; e < 3; ++e) {
        const glm::vec2 a = p[e], b = p[(e + 1) % 3];
        // Outward edge normal for either winding; the square is separated if all its corners
        // lie outside or on the edge's line.
        const glm::vec2 n = orientation * glm::vec2(b.y - a.y, a.x - b.x);
        const float nearest = std::min(n.x * lo.x, n.x * hi.x) + std::min(n.y * lo.y, n.y * hi.y);
        if (nearest >= glm::dot(n, a)) return false;
    }
    return true;
}

// Barycentrics of q in triangle p (unclamped).
glm::vec3 barycentricOf(const glm::vec2* p, glm::vec2 q) {
    const float area = cross2(p[1] - p[0], p[2] - p[0]);
    const float w0 = cross2(p[1] - q, p[2] - q) / area;
    const float w1 = cross2(p[2] - q, p[0] - q) / area;
    return glm::vec3(w0, w1, 1.0f - w0 - w1);
}

// Nearest point of the triangle to q, as barycentrics, and its squared distance.
glm::vec3 closestBarycentric(const glm::vec2* p, glm::vec2 q, float& distance2) {
    const glm::vec3 w = barycentricOf(p, q);
    if (w.x >= 0 && w.y >= 0 && w.z >= 0) {
        distance2 = 0;
        return w;
    }
    // Outside: the nearest point lies on one of the edges.
    glm::vec3 best(1, 0, 0);
    distance2 = std::numeric_limits<float>::max();
    for (int e = 0; e < 3; ++e) {
        const glm::vec2 a = p[e], b = p[(e + 1) % 3];
        const glm::vec2 ab = b - a;
        const float len2 = glm::dot(ab, ab);
        const float s = len2 > 0 ? std::clamp(glm::dot(q - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
        const glm::vec2 c = a + s * ab;
        const float d2 = glm::dot(q - c, q - c);
        if (d2 < distance2) {
            distance2 = d2;
            best = glm::vec3(0.0f);
            best[e] = 1.0f - s;
            best[(e + 1) % 3] = s;
        }
    }
    return best;
}

} // namespace

UvRasterizer::UvRasterizer(std::span<const glm::vec2> cornerUvs, int width, int height,
                           int samplesPerTexel)
    : mWidth(width), mHeight(height) {
    MESO_CHECK(cornerUvs.size() % 3 == 0, "corner count must be a multiple of 3");
    MESO_CHECK(width > 0 && height > 0, "target size must be positive");
    mGrid = int(std::lround(std::sqrt(double(samplesPerTexel))));
    MESO_CHECK(samplesPerTexel > 0 && mGrid * mGrid == samplesPerTexel,
               "samples per texel must be a perfect square");
    mCorners.resize(cornerUvs.size());
    mPlanes.resize(cornerUvs.size() / 3);
    for (size_t c = 0; c < cornerUvs.size(); ++c)
        mCorners[c] =
            glm::vec2(cornerUvs[c].x * float(width), (1.0f - cornerUvs[c].y) * float(height));
    mTilesX = (width + kTileSize - 1) / kTileSize;
    const int tilesY = (height + kTileSize - 1) / kTileSize;
    mBins.resize(size_t(mTilesX) * size_t(tilesY));
    for (size_t t = 0; t < mCorners.size() / 3; ++t) {
        const glm::vec2* p = &mCorners[3 * t];
        const float area = cross2(p[1] - p[0], p[2] - p[0]);
        if (!(std::abs(area) > 0)) continue; // zero area or NaN
        // Barycentric weights as linear functions of the texel-space point.
        auto plane = [&](glm::vec2 a, glm::vec2 b) {
            // w(q) = cross(a - q, b - q) / area, expanded.
            return glm::vec3(a.y - b.y, b.x - a.x, a.x * b.y - a.y * b.x) / area;
        };
        mPlanes[t] = Plane{plane(p[1], p[2]), plane(p[2], p[0])};
        const glm::vec2 lo = glm::min(p[0], glm::min(p[1], p[2]));
        const glm::vec2 hi = glm::max(p[0], glm::max(p[1], p[2]));
        // Texels [x0, x1] overlap the bounds (a texel touching the bounds counts).
        const int x0 = std::max(0, int(std::floor(lo.x)) - 1),
                  y0 = std::max(0, int(std::floor(lo.y)) - 1);
        const int x1 = std::min(width - 1, int(std::floor(hi.x))),
                  y1 = std::min(height - 1, int(std::floor(hi.y)));
        if (x0 > x1 || y0 > y1) continue;
        for (int ty = y0 / kTileSize; ty <= y1 / kTileSize; ++ty)
            for (int tx = x0 / kTileSize; tx <= x1 / kTileSize; ++tx)
                mBins[size_t(ty) * size_t(mTilesX) + size_t(tx)].push_back(uint32_t(t));
    }
}

void UvRasterizer::sampleTile(size_t tile, std::vector<TexelSample>& out) const {
    out.clear();
    const std::vector<uint32_t>& bin = mBins[tile];
    if (bin.empty()) return;
    const int g = mGrid, perTexel = g * g;
    const int tx = int(tile % size_t(mTilesX)), ty = int(tile / size_t(mTilesX));
    const int xBegin = tx * kTileSize, yBegin = ty * kTileSize;
    const int xEnd = std::min(mWidth, xBegin + kTileSize);
    const int yEnd = std::min(mHeight, yBegin + kTileSize);
    // The tile's samples as a grid of (xEnd - xBegin)·g × (yEnd - yBegin)·g points, row-major;
    // sample (i, j) of texel (x, y) sits at column (x - xBegin)·g + i, row (y - yBegin)·g + j.
    const int columns = (xEnd - xBegin) * g, rows = (yEnd - yBegin) * g;
    thread_local std::vector<float> qx, qy, weight0, weight1;
    thread_local std::vector<uint32_t> owner;
    qx.resize(size_t(columns)), qy.resize(size_t(rows));
    for (int c = 0; c < columns; ++c)
        qx[size_t(c)] = float(xBegin + c / g) + (float(c % g) + 0.5f) / float(g);
    for (int r = 0; r < rows; ++r)
        qy[size_t(r)] = float(yBegin + r / g) + (float(r % g) + 0.5f) / float(g);
    const size_t count = size_t(columns) * size_t(rows);
    owner.assign(count, kNoTriangle);
    weight0.resize(count), weight1.resize(count);

    // Triangle by triangle in index order over its bounds (one texel wider, for rounding): a
    // sample takes the first triangle that contains it, as testing the bin per sample would.
    for (uint32_t t : bin) {
        const glm::vec2* p = &mCorners[3 * size_t(t)];
        const glm::vec2 lo = glm::min(p[0], glm::min(p[1], p[2]));
        const glm::vec2 hi = glm::max(p[0], glm::max(p[1], p[2]));
        const int c0 = (std::max(xBegin, int(std::floor(lo.x)) - 1) - xBegin) * g;
        const int c1 = (std::min(xEnd - 1, int(std::floor(hi.x)) + 1) - xBegin + 1) * g;
        const int r0 = (std::max(yBegin, int(std::floor(lo.y)) - 1) - yBegin) * g;
        const int r1 = (std::min(yEnd - 1, int(std::floor(hi.y)) + 1) - yBegin + 1) * g;
        const Plane& plane = mPlanes[t];
        for (int r = r0; r < r1; ++r) {
            const float y0 = plane.w0.y * qy[size_t(r)], y1 = plane.w1.y * qy[size_t(r)];
            const size_t row = size_t(r) * size_t(columns);
            uint32_t* own = owner.data() + row;
            float* out0 = weight0.data() + row;
            float* out1 = weight1.data() + row;
            for (int c = c0; c < c1; ++c) {
                const float w0 = plane.w0.x * qx[size_t(c)] + y0 + plane.w0.z;
                const float w1 = plane.w1.x * qx[size_t(c)] + y1 + plane.w1.z;
                const float w2 = 1.0f - w0 - w1;
                // Branch-free selects (bit masks), so the loop vectorizes.
                const uint32_t take = uint32_t(0) - uint32_t((w0 >= 0) & (w1 >= 0) & (w2 >= 0) &
                                                             (own[c] == kNoTriangle));
                own[c] = (t & take) | (own[c] & ~take);
                out0[c] = std::bit_cast<float>((std::bit_cast<uint32_t>(w0) & take) |
                                               (std::bit_cast<uint32_t>(out0[c]) & ~take));
                out1[c] = std::bit_cast<float>((std::bit_cast<uint32_t>(w1) & take) |
                                               (std::bit_cast<uint32_t>(out1[c]) & ~take));
            }
        }
    }

    std::vector<uint32_t> overlapping;
    std::vector<TexelSample> texel(static_cast<size_t>(perTexel));
    for (int y = yBegin; y < yEnd; ++y)
        for (int x = xBegin; x < xEnd; ++x) {
            int insideCount = 0;
            for (int j = 0, k = 0; j < g; ++j) {
                const size_t row = size_t((y - yBegin) * g + j) * size_t(columns);
                for (int i = 0; i < g; ++i, ++k) {
                    const size_t at = row + size_t((x - xBegin) * g + i);
                    if (owner[at] == kNoTriangle) continue;
                    texel[size_t(k)] = TexelSample{
                        x, y, owner[at],
                        glm::vec3(weight0[at], weight1[at], 1.0f - weight0[at] - weight1[at])};
                    ++insideCount;
                }
            }
            if (insideCount < perTexel) {
                // Some samples lie outside every triangle: the texel counts if a triangle
                // overlaps its square, and those samples move into the nearest one.
                const glm::vec2 lo{float(x), float(y)};
                overlapping.clear();
                for (uint32_t t : bin)
                    if (overlapsTexel(&mCorners[3 * size_t(t)], lo)) overlapping.push_back(t);
                if (overlapping.empty()) continue;
                for (int k = 0; k < perTexel; ++k) {
                    const size_t i = size_t((y - yBegin) * g + k / g) * size_t(columns) +
                                     size_t((x - xBegin) * g + k % g);
                    if (owner[i] != kNoTriangle) continue;
                    const glm::vec2 q =
                        lo + (glm::vec2(float(k % g), float(k / g)) + 0.5f) / float(g);
                    TexelSample best{x, y, overlapping[0], glm::vec3(1, 0, 0)};
                    float bestDistance2 = std::numeric_limits<float>::max();
                    for (uint32_t t : overlapping) {
                        float d2;
                        const glm::vec3 w = closestBarycentric(&mCorners[3 * size_t(t)], q, d2);
                        // `overlapping` is sorted by index, so strict < keeps the lowest on ties.
                        if (d2 < bestDistance2)
                            bestDistance2 = d2, best.triangle = t, best.barycentric = w;
                    }
                    texel[size_t(k)] = best;
                }
            }
            for (TexelSample& sample : texel) {
                // Clamp rounding so weights are never negative and sum to one.
                sample.barycentric = glm::max(sample.barycentric, glm::vec3(0.0f));
                const float sum =
                    sample.barycentric.x + sample.barycentric.y + sample.barycentric.z;
                if (sum != 1.0f) sample.barycentric *= 1.0f / sum;
                out.push_back(sample);
            }
        }
}

} // namespace meso
