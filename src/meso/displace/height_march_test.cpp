// Closed-form checks of the CPU marchers on step and spike height fields, whose bilinear surface
// is flat or a one-texel linear ramp, so every first hit can be written down by hand.
#include <meso/displace/height_march.h>
#include <meso_support/displace/test_height_maps.h>

#include <gtest/gtest.h>

#include <cmath>

namespace meso {
namespace {

// makeTestHeightMap(kStep, 64): floor (h = 0) for x < 32, plateau (h = 1) for 32 ≤ x < 56.
// Bilinear ramp up between texel centres 31.5 and 32.5, where depth = 32.5 - x.
struct StepField {
    Image image = makeTestHeightMap(TestHeightMap::kStep, 64);
    HeightField field{&image, HeightWrap::kRepeat};
};

// A ray along +x, `slope` texels per unit depth, entering at (x, 4).
LayerRay rayAlongX(float x, float slope) {
    LayerRay ray;
    ray.entryTexels = {x, 4.0f};
    ray.slopeTexelsPerDepth = {slope, 0.0f};
    // cos θ of a ray moving `slope` texels per layer depth, over a layer 8 texels deep.
    ray.cosTheta = 8.0f / std::sqrt(8.0f * 8.0f + slope * slope);
    return ray;
}

// The wall hit of rayAlongX(28.3, 8): 28.3 + 8d = 32.5 - d, so d = 4.2 / 9.
constexpr float kWallDepth = 4.2f / 9.0f;
constexpr float kWallX = 28.3f + 8.0f * kWallDepth;

TEST(HeightMarchStep, ExactHitsTheFloorAtDepthOne) {
    StepField s;
    LayerHit hit = traceExact(s.field, rayAlongX(10.0f, 8.0f));
    EXPECT_NEAR(hit.depth, 1.0f, 1e-5f);
    EXPECT_NEAR(hit.texel.x, 18.0f, 1e-4f);
}

TEST(HeightMarchStep, ExactHitsTheWallRamp) {
    StepField s;
    LayerHit hit = traceExact(s.field, rayAlongX(28.3f, 8.0f));
    EXPECT_NEAR(hit.depth, kWallDepth, 1e-5f);
    EXPECT_NEAR(hit.texel.x, kWallX, 1e-4f);
}

TEST(HeightMarchStep, ExactHitsThePlateauTopAtDepthZero) {
    StepField s;
    LayerHit hit = traceExact(s.field, rayAlongX(40.0f, 8.0f));
    EXPECT_FLOAT_EQ(hit.depth, 0.0f);
    EXPECT_FLOAT_EQ(hit.texel.x, 40.0f);
}

TEST(HeightMarchStep, MaxMipHitsTheWallExactly) {
    StepField s;
    MaxMipmap mips = buildMaxMipmap(s.field);
    LayerHit hit = marchMaxMip(s.field, mips, rayAlongX(28.3f, 8.0f));
    EXPECT_NEAR(hit.texel.x, kWallX, 1e-3f);
}

TEST(HeightMarchStep, MaxMipHitsTheFloorExactly) {
    StepField s;
    MaxMipmap mips = buildMaxMipmap(s.field);
    LayerHit hit = marchMaxMip(s.field, mips, rayAlongX(10.0f, 8.0f));
    EXPECT_NEAR(hit.texel.x, 18.0f, 1e-3f);
    EXPECT_NEAR(hit.depth, 1.0f, 1e-5f);
}

TEST(HeightMarchStep, SteepIsWithinOneLayerBehindTheHit) {
    // Stated bound: the first layer at or below the surface, at most one layer (slope / n
    // texels) past the true hit and never before it.
    StepField s;
    const int steps = 10;
    LayerHit hit = marchSteep(s.field, rayAlongX(28.3f, 8.0f), steps);
    EXPECT_GE(hit.texel.x, kWallX - 1e-4f);
    EXPECT_LE(hit.texel.x, kWallX + 8.0f / steps + 1e-4f);
    EXPECT_EQ(hit.fetches, 6); // depths 0, 0.1, ..., 0.5
}

TEST(HeightMarchStep, PomIsExactWhereTheProfileIsLinear) {
    // On the floor the depth profile is constant, so the secant through the last two samples
    // is the profile itself.
    StepField s;
    LayerHit hit = marchPom(s.field, rayAlongX(10.0f, 8.0f), 7);
    EXPECT_NEAR(hit.texel.x, 18.0f, 1e-4f);
}

TEST(HeightMarchStep, PomIsWithinTheLastLayerAtTheWall) {
    StepField s;
    const int steps = 10;
    LayerHit hit = marchPom(s.field, rayAlongX(28.3f, 8.0f), steps);
    EXPECT_LE(std::abs(hit.texel.x - kWallX), 8.0f / steps);
}

TEST(HeightMarchStep, ReliefIsWithinTheHalvedLayer) {
    // Stated bound: one layer halved `binarySteps` times, the final midpoint within half of it.
    StepField s;
    const int steps = 10, binary = 6;
    LayerHit hit = marchRelief(s.field, rayAlongX(28.3f, 8.0f), steps, binary);
    EXPECT_LE(std::abs(hit.texel.x - kWallX), 8.0f / steps / float(1 << (binary + 1)) + 1e-4f);
}

TEST(HeightMarchStep, ParallaxOffsetIsLimitedToTheLayerDepth) {
    // One fetch at the entry (floor, depth 1): offset = slope · depth · cos θ, whose length is the
    // sine of the view angle times the layer depth (8 texels), never more.
    StepField s;
    LayerRay ray = rayAlongX(10.0f, 8.0f);
    LayerHit hit = marchParallax(s.field, ray);
    EXPECT_EQ(hit.fetches, 1);
    EXPECT_NEAR(hit.texel.x, 10.0f + 8.0f * ray.cosTheta, 1e-5f);
    EXPECT_LE(hit.texel.x - 10.0f, 8.0f);
}

TEST(HeightMarchStep, ParallaxIsExactForAFrontalView) {
    StepField s;
    LayerHit hit = marchParallax(s.field, rayAlongX(10.0f, 0.0f));
    EXPECT_FLOAT_EQ(hit.texel.x, 10.0f);
    EXPECT_FLOAT_EQ(hit.depth, 1.0f);
}

// A single texel column of height 1 at x = 20 over a floor: a spike two texels wide at its base.
Image spikeImage() {
    Image image(64, 8, 1);
    for (int y = 0; y < 8; ++y) image.at(20, y, 0) = 1.0f;
    return image;
}

// rayAlongX(1.3, 64) meets the rising ramp depth = 20.5 - x at 1.3 + 64 d = 20.5 - d.
constexpr float kSpikeDepth = 19.2f / 65.0f;
constexpr float kSpikeX = 1.3f + 64.0f * kSpikeDepth;

TEST(HeightMarchSpike, CoarseSteepStepsOverTheSpike) {
    Image image = spikeImage();
    HeightField field{&image, HeightWrap::kRepeat};
    LayerHit hit = marchSteep(field, rayAlongX(1.3f, 64.0f), 8);
    EXPECT_GT(std::abs(hit.texel.x - kSpikeX), 10.0f);
}

TEST(HeightMarchSpike, MaxMipFindsTheSpike) {
    Image image = spikeImage();
    HeightField field{&image, HeightWrap::kRepeat};
    MaxMipmap mips = buildMaxMipmap(field);
    LayerHit hit = marchMaxMip(field, mips, rayAlongX(1.3f, 64.0f));
    EXPECT_NEAR(hit.texel.x, kSpikeX, 1e-3f);
    EXPECT_NEAR(hit.depth, kSpikeDepth, 1e-5f);
}

TEST(HeightMarchSpike, MaxMipFrontalRayNeedsOneGather) {
    // A frontal ray never leaves its cell: the march starts at level 0 and one gather of the
    // cell's corners finds the hit.
    Image image(256, 256, 1);
    for (float& h : image.values()) h = 0.5f;
    HeightField field{&image, HeightWrap::kRepeat};
    MaxMipmap mips = buildMaxMipmap(field);
    LayerHit hit = marchMaxMip(field, mips, rayAlongX(100.3f, 0.0f));
    EXPECT_EQ(hit.fetches, 1);
    EXPECT_NEAR(hit.depth, 0.5f, 1e-6f);
}

TEST(HeightMarchSpike, ExactFindsTheSpikeWithClampWrap) {
    Image image = spikeImage();
    HeightField field{&image, HeightWrap::kClamp};
    LayerHit hit = traceExact(field, rayAlongX(1.3f, 64.0f));
    EXPECT_NEAR(hit.texel.x, kSpikeX, 1e-4f);
}

TEST(HeightMarchSpike, MaxMipWithClampMatchesExactPastTheEdge) {
    // The ray leaves the image at x = 64 and goes on over the clamped floor.
    Image image = spikeImage();
    HeightField field{&image, HeightWrap::kClamp};
    MaxMipmap mips = buildMaxMipmap(field);
    LayerRay ray = rayAlongX(40.0f, 40.0f);
    LayerHit exact = traceExact(field, ray);
    LayerHit hit = marchMaxMip(field, mips, ray);
    EXPECT_NEAR(exact.texel.x, 80.0f, 1e-4f);
    EXPECT_NEAR(hit.texel.x, exact.texel.x, 1e-3f);
}

TEST(HeightMarchSteps, AdaptiveCountSpansTheRange) {
    EXPECT_EQ(adaptiveStepCount(1.0f, 32, 128), 32);
    EXPECT_EQ(adaptiveStepCount(0.0f, 32, 128), 128);
    EXPECT_EQ(adaptiveStepCount(0.5f, 32, 128), 80);
}

TEST(HeightMarchRay, TangentViewMapsToTexelSlope) {
    // An eye up and to the +u side: the ray travels towards -u (texel -x), and for an eye
    // towards +v, towards -v, i.e. texel +y (rows go down).
    LayerRay ray = layerRayFromTangent({5, 5}, glm::vec3(1, 1, 1), 4.0f);
    EXPECT_NEAR(ray.slopeTexelsPerDepth.x, -4.0f, 1e-5f);
    EXPECT_NEAR(ray.slopeTexelsPerDepth.y, 4.0f, 1e-5f);
    EXPECT_NEAR(ray.cosTheta, 1.0f / std::sqrt(3.0f), 1e-6f);
}

// Self-shadowing: a light from +x rising 1 layer depth per 8 texels. Floor points whose path to
// the light meets the plateau (x + 8 r ≥ 32.5 for some rise r < 1, i.e. x > 24.5) are shadowed.
TEST(HeightShadowStep, FloorBehindTheWallIsInHardShadow) {
    StepField s;
    for (float x : {26.0f, 28.0f, 30.0f, 31.0f})
        EXPECT_EQ(lightVisibilityHard(s.field, {x, 4.0f}, 1.0f, {8.0f, 0.0f}, 64), 0.0f) << x;
}

TEST(HeightShadowStep, FloorFarFromTheWallIsLit) {
    StepField s;
    for (float x : {10.0f, 16.0f, 22.0f, 60.0f})
        EXPECT_EQ(lightVisibilityHard(s.field, {x, 4.0f}, 1.0f, {8.0f, 0.0f}, 64), 1.0f) << x;
}

TEST(HeightShadowStep, PlateauIsLit) {
    StepField s;
    EXPECT_EQ(lightVisibilityHard(s.field, {40.0f, 4.0f}, 0.0f, {8.0f, 0.0f}, 64), 1.0f);
}

TEST(HeightShadowStep, SoftShadowDarkensNearTheWallOnly) {
    StepField s;
    float nearWall = lightVisibilitySoft(s.field, {28.0f, 4.0f}, 1.0f, {8.0f, 0.0f}, 64, 8.0f);
    float far = lightVisibilitySoft(s.field, {16.0f, 4.0f}, 1.0f, {8.0f, 0.0f}, 64, 8.0f);
    EXPECT_LT(nearWall, 0.9f);
    EXPECT_FLOAT_EQ(far, 1.0f);
}

} // namespace
} // namespace meso

namespace meso {
namespace {

// The hierarchical march must agree with the cell-by-cell exact trace on every ray: over the
// thin spikes and the bricks, from frontal to grazing, in both wrap modes.
void expectMaxMipMatchesExact(const Image& image, HeightWrap wrap) {
    HeightField field{&image, wrap};
    MaxMipmap mips = buildMaxMipmap(field);
    uint32_t state = 12345u;
    auto random = [&state] {
        state = state * 1664525u + 1013904223u;
        return float(state >> 8) / 16777216.0f;
    };
    for (int r = 0; r < 400; ++r) {
        glm::vec2 entry(random() * float(image.width()), random() * float(image.height()));
        float angle = random() * 6.2831853f, tilt = random() * 1.45f; // up to 83 degrees
        glm::vec3 eye(std::sin(tilt) * std::cos(angle), std::sin(tilt) * std::sin(angle),
                      std::cos(tilt));
        LayerRay ray = layerRayFromTangent(entry, eye, 6.0f);
        LayerHit exact = traceExact(field, ray);
        LayerHit hit = marchMaxMip(field, mips, ray, 4096);
        ASSERT_NEAR(glm::length(hit.texel - exact.texel), 0.0f, 2e-3f) << r;
    }
}

TEST(HeightMarchRandom, MaxMipMatchesExactOnSpikes) {
    expectMaxMipMatchesExact(makeTestHeightMap(TestHeightMap::kSpikes, 64), HeightWrap::kRepeat);
}

TEST(HeightMarchRandom, MaxMipMatchesExactOnBricks) {
    expectMaxMipMatchesExact(makeTestHeightMap(TestHeightMap::kBricks, 64), HeightWrap::kRepeat);
}

TEST(HeightMarchRandom, MaxMipMatchesExactOnBumps) {
    expectMaxMipMatchesExact(makeTestHeightMap(TestHeightMap::kSmoothBumps, 64),
                             HeightWrap::kRepeat);
}

TEST(HeightMarchRandom, MaxMipMatchesExactWithClamp) {
    expectMaxMipMatchesExact(makeTestHeightMap(TestHeightMap::kSpikes, 64), HeightWrap::kClamp);
}

// Non-power-of-two maps: the max mipmap's nodes at the far edges cover fewer cells (45 × 27
// halves to 23 × 14, 12 × 7, ...), and the march clips them to the map.
Image oddSizedSpikes() {
    Image spikes = makeTestHeightMap(TestHeightMap::kSpikes, 64);
    Image image(45, 27, 1);
    for (int y = 0; y < 27; ++y)
        for (int x = 0; x < 45; ++x) image.at(x, y, 0) = spikes.at(x, y, 0);
    return image;
}

TEST(HeightMarchRandom, MaxMipMatchesExactOnANonPowerOfTwoMap) {
    expectMaxMipMatchesExact(oddSizedSpikes(), HeightWrap::kRepeat);
}

TEST(HeightMarchRandom, MaxMipMatchesExactOnANonPowerOfTwoMapWithClamp) {
    expectMaxMipMatchesExact(oddSizedSpikes(), HeightWrap::kClamp);
}

// A 45 × 27 step: plateau (h = 1) for 20 ≤ x < 37, floor elsewhere. The bilinear ramps run
// between texel centres 19.5 and 20.5 (depth 20.5 - x) and 36.5 and 37.5 (depth x - 36.5).
Image oddStepImage() {
    Image step(45, 27, 1);
    for (int y = 0; y < 27; ++y)
        for (int x = 20; x < 37; ++x) step.at(x, y, 0) = 1.0f;
    return step;
}

struct OddStepField {
    Image image = oddStepImage();
    HeightField field{&image, HeightWrap::kRepeat};
    MaxMipmap mips = buildMaxMipmap(field);
};

TEST(HeightMarchOddStep, MaxMipHitsTheRisingWall) {
    OddStepField s;
    // 16.3 + 8d = 20.5 - d.
    LayerHit hit = marchMaxMip(s.field, s.mips, rayAlongX(16.3f, 8.0f));
    EXPECT_NEAR(hit.depth, 4.2f / 9.0f, 1e-4f);
    EXPECT_NEAR(hit.texel.x, 16.3f + 8.0f * 4.2f / 9.0f, 1e-3f);
}

TEST(HeightMarchOddStep, MaxMipHitsTheFallingWallGoingLeft) {
    OddStepField s;
    // 42 - 8d = 36.5 + d.
    LayerHit hit = marchMaxMip(s.field, s.mips, rayAlongX(42.0f, -8.0f));
    EXPECT_NEAR(hit.depth, 5.5f / 9.0f, 1e-4f);
    EXPECT_NEAR(hit.texel.x, 42.0f - 8.0f * 5.5f / 9.0f, 1e-3f);
}

TEST(HeightMarchOddStep, MaxMipCrossesTheTileEdgeToTheFloor) {
    OddStepField s;
    // From x = 40 over the floor across the edge at x = 45 (texel 44 wraps to texel 0): the
    // floor at depth 1, x = 48, one tile over.
    LayerHit hit = marchMaxMip(s.field, s.mips, rayAlongX(40.0f, 8.0f));
    EXPECT_NEAR(hit.depth, 1.0f, 1e-5f);
    EXPECT_NEAR(hit.texel.x, 48.0f, 1e-3f);
}

} // namespace
} // namespace meso
