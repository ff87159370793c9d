#include <meso/bake/texel_sampler.h>

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace meso {
namespace {

// Every sample of `raster`, tile by tile.
std::vector<TexelSample> allSamples(const UvRasterizer& raster) {
    std::vector<TexelSample> all, tile;
    for (size_t t = 0; t < raster.tileCount(); ++t) {
        raster.sampleTile(t, tile);
        all.insert(all.end(), tile.begin(), tile.end());
    }
    return all;
}

glm::vec2 interpolate(std::span<const glm::vec2> uvs, const TexelSample& s) {
    const size_t c = 3 * size_t(s.triangle);
    return s.barycentric.x * uvs[c] + s.barycentric.y * uvs[c + 1] + s.barycentric.z * uvs[c + 2];
}

const std::vector<glm::vec2> kUnitSquare = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};

TEST(BakeTexelSampler, UnitSquareCoversEveryTexelOnce) {
    const UvRasterizer raster(kUnitSquare, 40, 24, 4);
    const std::vector<TexelSample> samples = allSamples(raster);
    ASSERT_EQ(samples.size(), size_t(40 * 24 * 4));
    std::vector<int> count(40 * 24, 0);
    for (const TexelSample& s : samples) ++count[size_t(s.y * 40 + s.x)];
    for (int c : count) EXPECT_EQ(c, 4);
}

TEST(BakeTexelSampler, SamplesInterpolateToTheirStratifiedPoints) {
    const UvRasterizer raster(kUnitSquare, 16, 16, 4);
    const std::vector<TexelSample> samples = allSamples(raster);
    for (size_t i = 0; i < samples.size(); ++i) {
        const TexelSample& s = samples[i];
        const int k = int(i % 4);
        // Point (x + (k%2 + 0.5)/2, y + (k/2 + 0.5)/2) in texel space; v is up.
        const glm::vec2 expected((float(s.x) + (float(k % 2) + 0.5f) / 2) / 16,
                                 1.0f - (float(s.y) + (float(k / 2) + 0.5f) / 2) / 16);
        const glm::vec2 uv = interpolate(kUnitSquare, s);
        EXPECT_NEAR(uv.x, expected.x, 1e-6f);
        EXPECT_NEAR(uv.y, expected.y, 1e-6f);
    }
}

// A thin sliver that misses every texel centre but crosses a row of texels: conservative
// coverage gives every crossed texel a sample inside the triangle.
TEST(BakeTexelSampler, PartlyCoveredTexelsAreSampledInsideTheTriangle) {
    // In texel space (8 × 8 target): from (0.1, 3.05) to (7.9, 3.05) to (7.9, 3.25).
    const std::vector<glm::vec2> sliver = {
        {0.1f / 8, 1 - 3.05f / 8}, {7.9f / 8, 1 - 3.05f / 8}, {7.9f / 8, 1 - 3.25f / 8}};
    const UvRasterizer raster(sliver, 8, 8, 1);
    const std::vector<TexelSample> samples = allSamples(raster);
    ASSERT_EQ(samples.size(), 8u);
    for (int i = 0; i < 8; ++i) {
        EXPECT_EQ(samples[size_t(i)].x, i);
        EXPECT_EQ(samples[size_t(i)].y, 3);
        const glm::vec3 w = samples[size_t(i)].barycentric;
        EXPECT_GE(std::min({w.x, w.y, w.z}), 0.0f);
        EXPECT_NEAR(w.x + w.y + w.z, 1.0f, 1e-6f);
    }
}

TEST(BakeTexelSampler, TexelsAwayFromTrianglesGetNoSamples) {
    // One triangle in the lower-left quarter of a 32 × 32 target.
    const std::vector<glm::vec2> corner = {{0, 0}, {0.25f, 0}, {0, 0.25f}};
    const UvRasterizer raster(corner, 32, 32, 1);
    for (const TexelSample& s : allSamples(raster)) {
        EXPECT_LT(s.x, 8);
        EXPECT_GE(s.y, 24);
        // The texel's corner nearest the origin lies below the hypotenuse x + (32 - y) = 8.
        EXPECT_LT(float(s.x) + float(32 - s.y - 1), 8.0f);
    }
}

TEST(BakeTexelSampler, ZeroAreaTrianglesAreSkipped) {
    const std::vector<glm::vec2> degenerate = {{0, 0}, {1, 1}, {0.5f, 0.5f}};
    const UvRasterizer raster(degenerate, 16, 16, 1);
    EXPECT_TRUE(allSamples(raster).empty());
}

// The lowest-index triangle whose barycentrics at texel-space point q are all >= 0, tested one
// triangle after another (the definition the tile rasterizer must reproduce), or -1.
int firstContaining(const std::vector<glm::vec2>& uvs, int width, int height, glm::vec2 q) {
    for (size_t t = 0; t < uvs.size() / 3; ++t) {
        glm::vec2 p[3];
        for (int k = 0; k < 3; ++k)
            p[k] = {uvs[3 * t + size_t(k)].x * float(width),
                    (1.0f - uvs[3 * t + size_t(k)].y) * float(height)};
        const float area =
            (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x);
        if (!(std::abs(area) > 0)) continue;
        auto weight = [&](glm::vec2 a, glm::vec2 b) {
            const glm::vec3 w = glm::vec3(a.y - b.y, b.x - a.x, a.x * b.y - a.y * b.x) / area;
            return w.x * q.x + w.y * q.y + w.z;
        };
        const float w0 = weight(p[1], p[2]), w1 = weight(p[2], p[0]), w2 = 1.0f - w0 - w1;
        if (w0 >= 0 && w1 >= 0 && w2 >= 0) return int(t);
    }
    return -1;
}

// Overlapping random triangles on a target whose size is no multiple of the tile size: every
// texel whose stratified points all lie in some triangle is sampled, and each sample takes the
// lowest-index triangle containing its point.
TEST(BakeTexelSampler, TilesAgreeWithTestingEveryTriangleInOrder) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<glm::vec2> uvs;
    for (int t = 0; t < 60; ++t) {
        const glm::vec2 centre(unit(random), unit(random));
        for (int k = 0; k < 3; ++k)
            uvs.push_back(centre + 0.3f * glm::vec2(unit(random) - 0.5f, unit(random) - 0.5f));
    }
    const int width = 77, height = 45, grid = 3;
    const UvRasterizer raster(uvs, width, height, grid * grid);
    const std::vector<TexelSample> samples = allSamples(raster);
    std::vector<int> perTexel(size_t(width * height), 0);
    for (const TexelSample& s : samples) ++perTexel[size_t(s.y * width + s.x)];
    size_t checked = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            bool allInside = true;
            for (int k = 0; k < grid * grid; ++k) {
                const glm::vec2 q =
                    glm::vec2(float(x), float(y)) +
                    (glm::vec2(float(k % grid), float(k / grid)) + 0.5f) / float(grid);
                allInside = allInside && firstContaining(uvs, width, height, q) >= 0;
            }
            if (allInside) {
                EXPECT_EQ(perTexel[size_t(y * width + x)], grid * grid) << x << "," << y;
            }
        }
    for (size_t i = 0; i < samples.size(); ++i) {
        const TexelSample& s = samples[i];
        const int k = int(i % size_t(grid * grid));
        const glm::vec2 q = glm::vec2(float(s.x), float(s.y)) +
                            (glm::vec2(float(k % grid), float(k / grid)) + 0.5f) / float(grid);
        const int expected = firstContaining(uvs, width, height, q);
        if (expected < 0) continue; // moved into the nearest overlapping triangle
        EXPECT_EQ(int(s.triangle), expected) << s.x << "," << s.y << " sample " << k;
        ++checked;
    }
    EXPECT_GT(checked, size_t(width * height)); // the triangles cover a good part of the target
}

} // namespace
} // namespace meso
