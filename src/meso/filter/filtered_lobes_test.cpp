#include <meso/filter/filtered_lobes.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace meso {

namespace {

// ∫ f(h) dω over the sphere by the midpoint rule in (θ, φ) about +Z; fine enough for lobes
// of exponent up to ~1000 tilted up to 40°.
double integrateSphere(const std::function<double(const glm::dvec3&)>& f, int thetaSteps = 1500,
                       int phiSteps = 360) {
    double sum = 0;
    const double dTheta = M_PI / thetaSteps, dPhi = 2 * M_PI / phiSteps;
    for (int i = 0; i < thetaSteps; ++i) {
        const double theta = (i + 0.5) * dTheta, st = std::sin(theta), ct = std::cos(theta);
        for (int j = 0; j < phiSteps; ++j) {
            const double phi = (j + 0.5) * dPhi;
            sum += f({st * std::cos(phi), st * std::sin(phi), ct}) * st;
        }
    }
    return sum * dTheta * dPhi;
}

glm::dvec3 tilted(double angle, double azimuth) {
    return {std::sin(angle) * std::cos(azimuth), std::sin(angle) * std::sin(azimuth),
            std::cos(angle)};
}

} // namespace

TEST(FilteredLobes, BlinnPhongLobeIsNormalized) {
    for (double s : {1.0, 32.0, 400.0}) {
        const glm::dvec3 axis = tilted(0.3, 1.0);
        const double e = integrateSphere([&](const glm::dvec3& h) {
            return blinnPhongNdf(axis, s, h) * std::max(0.0, glm::dot(axis, h));
        });
        EXPECT_NEAR(e, 1.0, 2e-3) << s;
    }
}

TEST(FilteredLobes, ToksvigConvolutionConservesEnergy) {
    for (double length : {1.0, 0.95, 0.7, 0.3})
        for (double s : {16.0, 256.0}) {
            const glm::dvec3 average = length * tilted(0.4, 2.0);
            const glm::dvec3 axis = glm::normalize(average);
            const double e = integrateSphere([&](const glm::dvec3& h) {
                return toksvigNdf(average, s, h) * std::max(0.0, glm::dot(axis, h));
            });
            EXPECT_NEAR(e, 1.0, 2e-3) << length << " " << s;
        }
}

TEST(FilteredLobes, ToksvigFactorIsOneForUnitAverageAndShrinksWithLength) {
    EXPECT_DOUBLE_EQ(toksvigFactor(1.0, 64.0), 1.0);
    // 1 / (f s) = 1 / s + (1 − |N|) / |N| (Toksvig 2005, eq. 3–4).
    const double f = toksvigFactor(0.9, 64.0);
    EXPECT_NEAR(1.0 / (f * 64.0), 1.0 / 64.0 + 0.1 / 0.9, 1e-12);
}

TEST(FilteredLobes, VmfMixtureConvolutionConservesEnergy) {
    std::vector<VmfLobe> lobes(3);
    lobes[0] = {0.5f, glm::vec3(tilted(0.35, 0.0)), 0.99f};
    lobes[1] = {0.3f, glm::vec3(tilted(0.35, M_PI)), 0.9f};
    lobes[2] = {0.2f, glm::vec3(0, 0, 1), 0.6f};
    for (double s : {8.0, 128.0, 1000.0}) {
        double total = 0;
        for (const VmfLobe& lobe : lobes) {
            const glm::dvec3 axis(lobe.meanDirection);
            total += integrateSphere([&](const glm::dvec3& h) {
                return vmfMixtureNdf(std::span(&lobe, 1), s, h) * std::max(0.0, glm::dot(axis, h));
            });
        }
        EXPECT_NEAR(total, 1.0, 2e-3) << s;
    }
}

TEST(FilteredLobes, VmfConvolvedExponentMatchesNumericConvolution) {
    // The spherical convolution of vMF(κ) normals with the Blinn-Phong lobe of exponent s,
    // evaluated on the axis, against Han et al.'s closed form κ s / (κ + s).
    const double kappa = 60, s = 100;
    const double numeric = integrateSphere([&](const glm::dvec3& n) {
        return std::exp(vmfLogDensity(kappa, n.z)) * blinnPhongNdf(n, s, {0, 0, 1});
    });
    const double closed = vmfMixtureNdf(
        std::vector<VmfLobe>{{1.0f, {0, 0, 1}, float(vmfMeanLength(kappa))}}, s, {0, 0, 1});
    // Small-angle analysis puts the closed form 2s / (κ (s + 2)) ≈ 3% above the exact value.
    EXPECT_NEAR(closed / numeric, 1.0, 0.05);
}

TEST(FilteredLobes, LeanGaussianConservesEnergy) {
    LeanMoments m;
    m.mean = {0.25, -0.1};
    // Covariance of slopes 0.04 (x), 0.01 (y), correlation 0.5: M = Σ + B Bᵀ.
    const double sxx = 0.04, syy = 0.01, sxy = 0.5 * std::sqrt(sxx * syy);
    m.second = {sxx + m.mean.x * m.mean.x, syy + m.mean.y * m.mean.y, sxy + m.mean.x * m.mean.y};
    for (double s : {10.0, 200.0}) {
        const double e = integrateSphere(
            [&](const glm::dvec3& h) { return leanNdf(m, s, h) * std::max(0.0, h.z); });
        EXPECT_NEAR(e, 1.0, 2e-3) << s;
    }
}

TEST(FilteredLobes, LeanOfOneNormalPeaksAtThatNormal) {
    const glm::dvec3 n = tilted(0.2, 0.7);
    const LeanMoments m = leanMomentsOfNormal(n);
    EXPECT_NEAR(glm::dot(leanMeanNormal(m), n), 1.0, 1e-12);
    const double peak = leanNdf(m, 64, n);
    EXPECT_GT(peak, leanNdf(m, 64, tilted(0.25, 0.7)));
    EXPECT_GT(peak, leanNdf(m, 64, tilted(0.2, 0.9)));
}

TEST(FilteredLobes, LeanClampsGrazingNormals) {
    const LeanMoments m = leanMomentsOfNormal({1, 0, 0});
    EXPECT_NEAR(glm::length(m.mean), std::sqrt(1 - kLeanMinZ * kLeanMinZ) / kLeanMinZ, 1e-9);
}

} // namespace meso
