#include <meso/filter/vmf.h>
#include <meso/filter/filtered_lobes.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace meso {

namespace {

// n samples of vMF(κ, μ) by Wood's (1994) method for S²: w = 1 + log(u + (1 − u) e^{−2κ}) / κ.
std::vector<glm::vec3> sampleVmf(double kappa, glm::dvec3 mu, size_t n, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    mu = glm::normalize(mu);
    const glm::dvec3 helper = std::abs(mu.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
    const glm::dvec3 t = glm::normalize(glm::cross(helper, mu)), b = glm::cross(mu, t);
    std::vector<glm::vec3> samples(n);
    for (glm::vec3& s : samples) {
        const double u = uniform(rng), phi = 2 * M_PI * uniform(rng);
        const double w = 1 + std::log(u + (1 - u) * std::exp(-2 * kappa)) / kappa;
        const double radial = std::sqrt(std::max(0.0, 1 - w * w));
        s = glm::vec3(w * mu + radial * (std::cos(phi) * t + std::sin(phi) * b));
    }
    return samples;
}

double relativeError(double estimate, double truth) { return std::abs(estimate - truth) / truth; }

} // namespace

TEST(Vmf, ConcentrationInvertsMeanLength) {
    for (double kappa : {0.01, 0.5, 2.0, 10.0, 100.0, 5000.0})
        EXPECT_LT(relativeError(vmfConcentration(vmfMeanLength(kappa)), kappa), 1e-6) << kappa;
}

TEST(Vmf, MeanLengthHasKnownValues) {
    EXPECT_NEAR(vmfMeanLength(1.0), 1.0 / std::tanh(1.0) - 1.0, 1e-12);
    EXPECT_NEAR(vmfMeanLength(1e-5), 1e-5 / 3, 1e-12);
    EXPECT_NEAR(vmfMeanLength(1000.0), 0.999, 1e-9);
}

TEST(Vmf, ConcentrationClampsDegenerateLengths) {
    EXPECT_EQ(vmfConcentration(0.0), kMinConcentration);
    EXPECT_EQ(vmfConcentration(1.0), kMaxConcentration);
}

TEST(Vmf, DensityIntegratesToOneOverTheSphere) {
    for (double kappa : {0.1, 5.0, 300.0}) {
        // ∫ p dω = 2π ∫ p(cos θ) d(cos θ), midpoint rule in t = cos θ.
        const int steps = 200000;
        double sum = 0;
        for (int i = 0; i < steps; ++i) {
            const double t = -1 + (i + 0.5) * 2.0 / steps;
            sum += std::exp(vmfLogDensity(kappa, t));
        }
        EXPECT_NEAR(sum * 2 * M_PI * 2.0 / steps, 1.0, 1e-4) << kappa;
    }
}

TEST(Vmf, SingleLobeFitRecoversKnownConcentrationWithinFivePercent) {
    for (double kappa : {5.0, 30.0, 200.0}) {
        const auto samples = sampleVmf(kappa, {0.3, -0.2, 1.0}, 20000, 7);
        const auto lobes = fitVmfMixture(samples, {}, 1, 0);
        ASSERT_EQ(lobes.size(), 1u);
        EXPECT_LT(relativeError(vmfConcentration(lobes[0].meanLength), kappa), 0.05) << kappa;
        EXPECT_GT(glm::dot(glm::dvec3(lobes[0].meanDirection),
                           glm::normalize(glm::dvec3(0.3, -0.2, 1.0))),
                  0.999);
    }
}

TEST(Vmf, EmSeparatesTwoLobesWithTheirWeightsAndConcentrations) {
    const double tilt = 0.5;
    const glm::dvec3 a(std::sin(tilt), 0, std::cos(tilt)), b(-std::sin(tilt), 0, std::cos(tilt));
    auto samples = sampleVmf(150.0, a, 18000, 11);
    const auto second = sampleVmf(40.0, b, 12000, 12);
    samples.insert(samples.end(), second.begin(), second.end());
    const auto lobes = fitVmfMixture(samples, {}, 2, 30);
    ASSERT_EQ(lobes.size(), 2u);
    EXPECT_NEAR(lobes[0].weight, 0.6, 0.01);
    EXPECT_NEAR(lobes[1].weight, 0.4, 0.01);
    EXPECT_GT(glm::dot(glm::dvec3(lobes[0].meanDirection), a), 0.999);
    EXPECT_GT(glm::dot(glm::dvec3(lobes[1].meanDirection), b), 0.998);
    EXPECT_LT(relativeError(vmfConcentration(lobes[0].meanLength), 150.0), 0.05);
    EXPECT_LT(relativeError(vmfConcentration(lobes[1].meanLength), 40.0), 0.05);
}

TEST(Vmf, MixtureOfIdenticalNormalsKeepsOneLobe) {
    const std::vector<glm::vec3> same(10, glm::vec3(0, 0, 1));
    const auto lobes = fitVmfMixture(same, {}, 3, 10);
    ASSERT_EQ(lobes.size(), 3u);
    EXPECT_FLOAT_EQ(lobes[0].weight, 1.0f);
    EXPECT_FLOAT_EQ(lobes[1].weight, 0.0f);
    EXPECT_FLOAT_EQ(lobes[2].weight, 0.0f);
    EXPECT_NEAR(lobes[0].meanLength, 1.0f, 1e-6f);
}

TEST(Vmf, EmptyInputGivesOneLobeAlongZ) {
    const auto lobes = fitVmfMixture({}, {}, 2, 5);
    EXPECT_FLOAT_EQ(lobes[0].weight, 1.0f);
    EXPECT_FLOAT_EQ(lobes[0].meanDirection.z, 1.0f);
    EXPECT_FLOAT_EQ(lobes[1].weight, 0.0f);
}

TEST(Vmf, WeightsActLikeRepeatedSamples) {
    const std::vector<glm::vec3> normals{glm::normalize(glm::vec3(0.3f, 0, 1)),
                                         glm::normalize(glm::vec3(-0.3f, 0, 1))};
    const std::vector<float> weights{3, 1};
    const std::vector<glm::vec3> repeated{normals[0], normals[0], normals[0], normals[1]};
    const auto weighted = fitVmfMixture(normals, weights, 1, 0);
    const auto plain = fitVmfMixture(repeated, {}, 1, 0);
    EXPECT_NEAR(weighted[0].meanLength, plain[0].meanLength, 1e-6f);
    EXPECT_NEAR(weighted[0].meanDirection.x, plain[0].meanDirection.x, 1e-6f);
}

TEST(Vmf, MeanBlinnPhongOverALobeMatchesSampledNormals) {
    // The closed form against the sample mean of pow(n·h, s) over normals drawn from the lobe.
    const glm::dvec3 mu = glm::normalize(glm::dvec3(0.2, -0.1, 1.0));
    const auto samples = sampleVmf(60.0, mu, 200000, 21);
    for (double angle : {0.0, 0.1, 0.2}) {
        const glm::dvec3 h =
            glm::normalize(mu + glm::dvec3(std::sin(angle), 0, 0) / std::cos(angle));
        double mean = 0;
        for (const glm::vec3& n : samples)
            mean += std::pow(std::max(0.0, glm::dot(glm::dvec3(n), h)), 256.0);
        mean /= double(samples.size());
        EXPECT_NEAR(vmfMeanBlinnPhong(mu, 60.0, 256.0, h), mean, 0.03 * mean + 1e-4) << angle;
    }
}

TEST(Vmf, MeanBlinnPhongOfASharpLobeIsTheLobeItself) {
    // κ = 1e5 (one normal): exp(s (μ·h − 1)), which is pow(μ·h, s) to 1% within the lobe.
    const glm::dvec3 mu(0, 0, 1);
    for (double angle : {0.0, 0.03, 0.06}) {
        const glm::dvec3 h(std::sin(angle), 0, std::cos(angle));
        EXPECT_NEAR(vmfMeanBlinnPhong(mu, 1e5, 256.0, h), std::pow(std::cos(angle), 256.0),
                    0.01 * std::pow(std::cos(angle), 256.0))
            << angle;
    }
}

} // namespace meso
