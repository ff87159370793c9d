// The CPU tangent frame: the decode of a MikkTSpace renderer and its exact inverse.
#include <meso/tangent/frame.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace meso {
namespace {

void expectNear(const glm::vec3& a, const glm::vec3& b, float tolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

SurfaceFrame orthonormalFrame(float sign) {
    SurfaceFrame f;
    f.normal = glm::vec3(0, 0, 1);
    f.tangent = glm::vec3(1, 0, 0);
    f.sign = sign;
    f.bitangent = sign * glm::cross(f.normal, f.tangent);
    return f;
}

// An unnormalized, non-orthogonal frame near the identity, as interpolation produces, with a
// random handedness.
SurfaceFrame skewedFrame(std::mt19937& random, std::uniform_real_distribution<float>& u) {
    SurfaceFrame f;
    f.normal = glm::vec3(0.2f * u(random), 0.2f * u(random), 0.7f + 0.3f * u(random));
    f.tangent = glm::vec3(0.8f + 0.3f * u(random), 0.3f * u(random), 0.3f * u(random));
    f.sign = u(random) < 0 ? -1.0f : 1.0f;
    f.bitangent = glm::vec3(0.3f * u(random), f.sign * (0.8f + 0.2f * u(random)), 0.2f * u(random));
    return f;
}

TEST(TangentFrame, AxesMapToTheFrame) {
    const SurfaceFrame f = orthonormalFrame(1.0f);
    expectNear(tangentToObject({0, 0, 1}, f), {0, 0, 1}, 1e-7f);
    expectNear(tangentToObject({1, 0, 0}, f), {1, 0, 0}, 1e-7f);
    expectNear(tangentToObject({0, 1, 0}, f), {0, 1, 0}, 1e-7f); // +Y green is +B
}

TEST(TangentFrame, NegativeSignMirrorsTheBitangent) {
    const SurfaceFrame f = orthonormalFrame(-1.0f);
    expectNear(tangentToObject({0, 1, 0}, f), {0, -1, 0}, 1e-7f);
    expectNear(tangentToObject({1, 0, 0}, f), {1, 0, 0}, 1e-7f);
}

// Unnormalized, non-orthogonal frames (what interpolation produces): the decode is the linear
// map followed by normalization, and objectToTangent inverts it exactly.
TEST(TangentFrame, RoundTripThroughSkewedFrames) {
    std::mt19937 random(5);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int i = 0; i < 1000; ++i) {
        const SurfaceFrame f = skewedFrame(random, u);
        const glm::vec3 n = glm::normalize(glm::vec3(0.6f * u(random), 0.6f * u(random), 1.0f));
        for (const BitangentMode mode : {BitangentMode::kPerPixel, BitangentMode::kPerVertex}) {
            const glm::vec3 object = tangentToObject(n, f, mode);
            EXPECT_NEAR(glm::length(object), 1.0f, 1e-6f);
            expectNear(objectToTangent(object, f, mode), n, 2e-5f);
        }
    }
}

TEST(TangentFrame, DecodeIsTheNormalizedLinearMap) {
    SurfaceFrame f;
    f.normal = glm::vec3(0.1f, 0.0f, 0.9f);
    f.tangent = glm::vec3(1.2f, 0.1f, 0.0f);
    f.sign = 1.0f;
    const glm::vec3 n(0.3f, -0.2f, 0.93f);
    const glm::vec3 b = glm::cross(f.normal, f.tangent);
    expectNear(tangentToObject(n, f), glm::normalize(n.x * f.tangent + n.y * b + n.z * f.normal),
               1e-6f);
}

TEST(TangentFrame, PerVertexAndPerPixelAgreeAtAVertex) {
    const glm::vec3 normals[3] = {
        glm::normalize(glm::vec3(0.1f, 0, 1)), {0, 0, 1}, glm::normalize(glm::vec3(0, 0.2f, 1))};
    const glm::vec4 tangents[3] = {{1, 0, 0, 1}, {0.9f, 0.1f, 0, 1}, {1, -0.1f, 0, 1}};
    const SurfaceFrame atVertex = interpolateFrame(normals, tangents, {1, 0, 0});
    const glm::vec3 n = glm::normalize(glm::vec3(0.3f, 0.4f, 1.0f));
    expectNear(tangentToObject(n, atVertex, BitangentMode::kPerPixel),
               tangentToObject(n, atVertex, BitangentMode::kPerVertex), 1e-6f);
    // Inside the triangle the two modes differ (the per-vertex bitangent is interpolated).
    const SurfaceFrame inside = interpolateFrame(normals, tangents, {0.3f, 0.3f, 0.4f});
    const glm::vec3 pixel = frameBitangent(inside, BitangentMode::kPerPixel);
    const glm::vec3 vertex = frameBitangent(inside, BitangentMode::kPerVertex);
    EXPECT_GT(glm::length(pixel - vertex), 1e-4f);
}

// The single-precision inverse agrees with the double one on the skewed frames above, and on
// near-singular frames takes the double path (the same result bit for bit).
TEST(TangentFrame, FastInverseAgreesWithTheDoubleOne) {
    std::mt19937 random(9);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    float worst = 0;
    for (int i = 0; i < 10000; ++i) {
        const SurfaceFrame f = skewedFrame(random, u);
        const glm::vec3 object = glm::normalize(glm::vec3(u(random), u(random), u(random) + 1.5f));
        for (const BitangentMode mode : {BitangentMode::kPerPixel, BitangentMode::kPerVertex}) {
            const glm::vec3 d =
                objectToTangentFast(object, f, mode) - objectToTangent(object, f, mode);
            worst = std::max(worst, std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}));
        }
    }
    EXPECT_LT(worst, 2e-6f);
    EXPECT_GT(worst, 0.0f); // single precision differs somewhere: the fast path did run

    SurfaceFrame nearlySingular = orthonormalFrame(1.0f);
    nearlySingular.tangent = glm::vec3(1e-7f, 0, 1); // almost parallel to the normal
    const glm::vec3 object = glm::normalize(glm::vec3(0.3f, -0.2f, 1.0f));
    const glm::vec3 fast = objectToTangentFast(object, nearlySingular);
    const glm::vec3 exact = objectToTangent(object, nearlySingular);
    EXPECT_EQ(fast.x, exact.x);
    EXPECT_EQ(fast.y, exact.y);
    EXPECT_EQ(fast.z, exact.z);
}

TEST(TangentFrame, DegenerateFramesNeverGiveNan) {
    SurfaceFrame zero;
    zero.normal = zero.tangent = zero.bitangent = glm::vec3(0.0f);
    const glm::vec3 a = tangentToObject({0, 0, 1}, zero);
    const glm::vec3 b = objectToTangent({0, 0, 1}, zero);
    for (int k = 0; k < 3; ++k) {
        EXPECT_TRUE(std::isfinite(a[k]));
        EXPECT_TRUE(std::isfinite(b[k]));
    }
    SurfaceFrame colinear = orthonormalFrame(1.0f);
    colinear.tangent = colinear.normal; // T ∥ N: singular
    const glm::vec3 c = objectToTangent(glm::normalize(glm::vec3(0.2f, 0.1f, 1.0f)), colinear);
    EXPECT_NEAR(glm::length(c), 1.0f, 1e-6f);
}

} // namespace
} // namespace meso
