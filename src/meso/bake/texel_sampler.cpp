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
    const std::vector<uint32_t>& bin = mBins[tile];
    if (bin.empty()) {
        out.clear();
        return;
    }
    const int g = mGrid, perTexel = g * g;
    const int tx = int(tile % size_t(mTilesX)), ty = int(tile / size_t(mTilesX));
    const int xBegin = tx * kTileSize, yBegin = ty * kTileSize;
    const int xEnd = std::min(mWidth, xBegin + kTileSize);
    const int yEnd = std::min(mHeight, yBegin + kTileSize);
    const int tileWidth = xEnd - xBegin, tileHeight = yEnd - yBegin;
    // The tile's samples as a grid of tileWidth·g × tileHeight·g points, row-major; sample
    // (i, j) of texel (x, y) sits at column (x - xBegin)·g + i, row (y - yBegin)·g + j.
    const int columns = tileWidth * g, rows = tileHeight * g;
    thread_local std::vector<float> qx, qy, weight0, weight1;
    // owner: the bin position of the first triangle containing the sample, or kNoTriangle.
    thread_local std::vector<uint32_t> owner;
    // near[texel]: some triangle's bounds (one texel wider) reach the texel; only such a texel
    // can be partly covered, so only those are tested against the bin's triangles.
    thread_local std::vector<uint8_t> near;
    qx.resize(size_t(columns)), qy.resize(size_t(rows));
    for (int c = 0; c < columns; ++c)
        qx[size_t(c)] = float(xBegin + c / g) + (float(c % g) + 0.5f) / float(g);
    for (int r = 0; r < rows; ++r)
        qy[size_t(r)] = float(yBegin + r / g) + (float(r % g) + 0.5f) / float(g);
    const size_t count = size_t(columns) * size_t(rows);
    owner.assign(count, kNoTriangle);
    weight0.resize(count), weight1.resize(count);
    near.assign(size_t(tileWidth) * size_t(tileHeight), 0);

    // Triangle by triangle in index order over its bounds (one texel wider, for rounding): a
    // sample takes the first triangle that contains it, as testing the bin per sample would.
    for (uint32_t b = 0; b < uint32_t(bin.size()); ++b) {
        const uint32_t t = bin[b];
        const glm::vec2* p = &mCorners[3 * size_t(t)];
        const glm::vec2 lo = glm::min(p[0], glm::min(p[1], p[2]));
        const glm::vec2 hi = glm::max(p[0], glm::max(p[1], p[2]));
        const int x0 = std::max(xBegin, int(std::floor(lo.x)) - 1) - xBegin;
        const int x1 = std::min(xEnd - 1, int(std::floor(hi.x)) + 1) - xBegin + 1;
        const int y0 = std::max(yBegin, int(std::floor(lo.y)) - 1) - yBegin;
        const int y1 = std::min(yEnd - 1, int(std::floor(hi.y)) + 1) - yBegin + 1;
        for (int y = y0; y < y1; ++y)
            std::fill(&near[size_t(y * tileWidth + x0)], &near[size_t(y * tileWidth + x1)], 1);
        const int c0 = x0 * g, c1 = x1 * g, r0 = y0 * g, r1 = y1 * g;
        const Plane& plane = mPlanes[t];
        for (int r = r0; r < r1; ++r) {
            const float w0y = plane.w0.y * qy[size_t(r)], w1y = plane.w1.y * qy[size_t(r)];
            const size_t row = size_t(r) * size_t(columns);
            uint32_t* own = owner.data() + row;
            float* out0 = weight0.data() + row;
            float* out1 = weight1.data() + row;
            for (int c = c0; c < c1; ++c) {
                const float w0 = plane.w0.x * qx[size_t(c)] + w0y + plane.w0.z;
                const float w1 = plane.w1.x * qx[size_t(c)] + w1y + plane.w1.z;
                const float w2 = 1.0f - w0 - w1;
                // Branch-free selects (bit masks), so the loop vectorizes.
                const uint32_t take = uint32_t(0) - uint32_t((w0 >= 0) & (w1 >= 0) & (w2 >= 0) &
                                                             (own[c] == kNoTriangle));
                own[c] = (b & take) | (own[c] & ~take);
                out0[c] = std::bit_cast<float>((std::bit_cast<uint32_t>(w0) & take) |
                                               (std::bit_cast<uint32_t>(out0[c]) & ~take));
                out1[c] = std::bit_cast<float>((std::bit_cast<uint32_t>(w1) & take) |
                                               (std::bit_cast<uint32_t>(out1[c]) & ~take));
            }
        }
    }

    // Clamps rounding so weights are never negative and sum to one: w < 0 ? 0 : w as
    // glm::max(w, 0) does (keeping -0), then a scale that is exactly 1 where the sum is.
    auto normalized = [](float& w0, float& w1, float& w2) {
        w0 = w0 < 0.0f ? 0.0f : w0, w1 = w1 < 0.0f ? 0.0f : w1, w2 = w2 < 0.0f ? 0.0f : w2;
        const float sum = w0 + w1 + w2;
        const float inverse = 1.0f / sum; // unconditional, so that the loop below vectorizes
        const float scale = sum != 1.0f ? inverse : 1.0f;
        w0 *= scale, w1 *= scale, w2 *= scale;
    };
    // Every sample's weights, normalized for the whole grid in one loop that vectorizes
    // (garbage where no triangle owns a sample; those are never read).
    thread_local std::vector<float> weight2;
    weight2.resize(count);
    {
        float* __restrict n0 = weight0.data();
        float* __restrict n1 = weight1.data();
        float* __restrict n2 = weight2.data();
        for (size_t i = 0; i < count; ++i) {
            float w0 = n0[i], w1 = n1[i], w2 = 1.0f - w0 - w1;
            normalized(w0, w1, w2);
            n0[i] = w0, n1[i] = w1, n2[i] = w2;
        }
    }
    auto insideSample = [&](int x, int y, size_t at) {
        return TexelSample{xBegin + x, yBegin + y, bin[owner[at]],
                           glm::vec3(weight0[at], weight1[at], weight2[at])};
    };

    // Each covered texel's group is the bin position of its first sample's triangle; texels are
    // emitted group by group (a stable counting sort), so that a 16-sample packet usually lies
    // in one low triangle and shares one set of corners across its lanes. Samples outside every
    // triangle, in texels that edges only partly cover, are moved into the nearest overlapping
    // triangle here; such texels' samples are kept whole in `moved` (perTexel per texel).
    constexpr uint32_t kUncovered = ~0u;
    constexpr uint32_t kMovedFlag = 1u << 31;
    thread_local std::vector<uint32_t> texelGroup, texelMoved, groupStart;
    thread_local std::vector<TexelSample> moved;
    texelGroup.assign(size_t(tileWidth) * size_t(tileHeight), kUncovered);
    texelMoved.resize(texelGroup.size()); // read only where texelGroup has kMovedFlag
    groupStart.assign(bin.size() + 1, 0);
    moved.clear();
    // Texels of one group mostly follow one another: counts are kept per run, not per texel.
    uint32_t runGroup = 0, runLength = 0;
    std::vector<uint32_t> overlapping;
    for (int y = 0; y < tileHeight; ++y)
        for (int x = 0; x < tileWidth; ++x) {
            const size_t texel = size_t(y * tileWidth + x);
            const size_t firstSample = size_t(y * g) * size_t(columns) + size_t(x * g);
            bool inside = owner[firstSample] != kNoTriangle;
            for (int j = 0; j < g && inside && g > 1; ++j) { // one sample: checked already
                const uint32_t* own = owner.data() + firstSample + size_t(j) * size_t(columns);
                for (int i = 0; i < g; ++i) inside &= own[i] != kNoTriangle;
            }
            uint32_t group = owner[firstSample];
            if (!inside) {
                if (!near[texel]) continue; // no triangle comes near: uncovered
                // The texel counts if a triangle overlaps its square, and its outside samples
                // move into the nearest one.
                const glm::vec2 lo{float(xBegin + x), float(yBegin + y)};
                overlapping.clear();
                for (uint32_t b = 0; b < uint32_t(bin.size()); ++b)
                    if (overlapsTexel(&mCorners[3 * size_t(bin[b])], lo)) overlapping.push_back(b);
                if (overlapping.empty()) continue;
                texelMoved[texel] = uint32_t(moved.size() / size_t(perTexel));
                for (int k = 0; k < perTexel; ++k) {
                    const size_t at =
                        size_t(y * g + k / g) * size_t(columns) + size_t(x * g + k % g);
                    if (owner[at] != kNoTriangle) {
                        moved.push_back(insideSample(x, y, at));
                        continue;
                    }
                    const glm::vec2 q =
                        lo + (glm::vec2(float(k % g), float(k / g)) + 0.5f) / float(g);
                    uint32_t nearest = overlapping[0];
                    glm::vec3 w(1, 0, 0);
                    float bestDistance2 = std::numeric_limits<float>::max();
                    for (uint32_t b : overlapping) {
                        float d2;
                        const glm::vec3 c =
                            closestBarycentric(&mCorners[3 * size_t(bin[b])], q, d2);
                        // Ascending bin positions are ascending triangle indices, so strict <
                        // keeps the lowest index on ties.
                        if (d2 < bestDistance2) bestDistance2 = d2, nearest = b, w = c;
                    }
                    normalized(w.x, w.y, w.z);
                    moved.push_back(TexelSample{xBegin + x, yBegin + y, bin[nearest], w});
                    if (k == 0) group = nearest;
                }
                texelGroup[texel] = group | kMovedFlag;
            } else
                texelGroup[texel] = group;
            if (group != runGroup) {
                groupStart[size_t(runGroup) + 1] += runLength;
                runGroup = group, runLength = 0;
            }
            ++runLength;
        }
    groupStart[size_t(runGroup) + 1] += runLength;
    for (size_t k = 1; k < groupStart.size(); ++k) groupStart[k] += groupStart[k - 1];

    out.resize(size_t(groupStart.back()) * size_t(perTexel)); // every element is written below
    // Written run by run: `to` walks the current group's slots, saved when the group changes.
    uint32_t cursorGroup = 0;
    TexelSample* to = out.data() + size_t(groupStart[0]) * size_t(perTexel);
    for (int y = 0; y < tileHeight; ++y)
        for (int x = 0; x < tileWidth; ++x) {
            const size_t texel = size_t(y * tileWidth + x);
            const uint32_t code = texelGroup[texel];
            if (code == kUncovered) continue;
            const uint32_t group = code & ~kMovedFlag;
            if (group != cursorGroup) {
                groupStart[cursorGroup] = uint32_t((to - out.data()) / perTexel);
                cursorGroup = group;
                to = out.data() + size_t(groupStart[group]) * size_t(perTexel);
            }
            if (code & kMovedFlag)
                std::copy_n(&moved[size_t(texelMoved[texel]) * size_t(perTexel)], perTexel, to);
            else if (g == 1) // the common case, without the sub-grid loops
                to[0] = insideSample(x, y, size_t(y) * size_t(columns) + size_t(x));
            else
                for (int j = 0, k = 0; j < g; ++j) {
                    const size_t row = size_t(y * g + j) * size_t(columns) + size_t(x * g);
                    for (int i = 0; i < g; ++i, ++k) to[k] = insideSample(x, y, row + size_t(i));
                }
            to += perTexel;
        }
}

} // namespace meso
