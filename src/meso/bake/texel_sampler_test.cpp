#include <meso/bake/texel_sampler.h>

#include <gtest/gtest.h>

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

} // namespace
} // namespace meso
