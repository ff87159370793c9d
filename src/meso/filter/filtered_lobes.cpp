// Filtered specular lobes after Toksvig 2005, Han et al. 2007 and Olano & Baker 2010
// (see filtered_lobes.h).
#include <meso/filter/filtered_lobes.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace meso {

double blinnPhongNdf(const glm::dvec3& axis, double exponent, const glm::dvec3& halfVector) {
    const double c = glm::dot(axis, halfVector);
    if (c <= 0) return 0;
    return (exponent + 2.0) / (2.0 * std::numbers::pi) * std::pow(c, exponent);
}

double toksvigFactor(double averageLength, double exponent) {
    const double length = std::clamp(averageLength, 1e-9, 1.0);
    // Toksvig 2005, eq. 4: f = |N̄| / (|N̄| + s (1 − |N̄|)).
    return length / (length + exponent * (1.0 - length));
}

double toksvigNdf(const glm::dvec3& average, double exponent, const glm::dvec3& halfVector) {
    const double length = glm::length(average);
    if (length <= 1e-9) return blinnPhongNdf({0, 0, 1}, 0.0, halfVector);
    return blinnPhongNdf(average / length, toksvigFactor(length, exponent) * exponent, halfVector);
}

double vmfConvolvedExponent(double concentration, double exponent) {
    return concentration * exponent / (concentration + exponent);
}

double vmfMeanBlinnPhong(const glm::dvec3& mu, double concentration, double exponent,
                         const glm::dvec3& halfVector) {
    const double k = concentration, s = exponent;
    const double r = glm::length(k * mu + s * halfVector);
    // sinh R / sinh κ · e^−s = e^(R − κ − s) (1 − e^−2R) / (1 − e^−2κ), R − κ written so that
    // it keeps its digits when κ ≫ s.
    const double excess = (s * s + 2.0 * k * s * glm::dot(mu, halfVector)) / (r + k) - s;
    return k / r * std::exp(excess) * -std::expm1(-2.0 * r) / -std::expm1(-2.0 * k);
}

double vmfMixtureNdf(std::span<const VmfLobe> lobes, double exponent,
                     const glm::dvec3& halfVector) {
    double sum = 0;
    for (const VmfLobe& lobe : lobes) {
        if (lobe.weight <= 0) continue;
        const double kappa = vmfConcentration(lobe.meanLength);
        const glm::dvec3 axis = glm::normalize(glm::dvec3(lobe.meanDirection));
        sum += lobe.weight * blinnPhongNdf(axis, vmfConvolvedExponent(kappa, exponent), halfVector);
    }
    return sum;
}

double blinnPhongSlopeVariance(double exponent) { return 1.0 / (exponent + 2.0); }

LeanMoments leanMomentsOfNormal(const glm::dvec3& normal) {
    const double z = std::max(normal.z, kLeanMinZ);
    const glm::dvec2 b(normal.x / z, normal.y / z);
    const double length = glm::length(b),
                 limit = std::sqrt(1.0 - kLeanMinZ * kLeanMinZ) / kLeanMinZ;
    const glm::dvec2 slope = length > limit ? b * (limit / length) : b;
    LeanMoments m;
    m.mean = slope;
    m.second = {slope.x * slope.x, slope.y * slope.y, slope.x * slope.y};
    return m;
}

glm::dvec3 leanCovariance(const LeanMoments& moments, double exponent) {
    const double base = blinnPhongSlopeVariance(exponent);
    const glm::dvec2 b = moments.mean;
    const double xx = std::max(0.0, moments.second.x - b.x * b.x) + base;
    const double yy = std::max(0.0, moments.second.y - b.y * b.y) + base;
    double xy = moments.second.z - b.x * b.y;
    // Keep Σ positive definite when rounding pushed the correlation past ±1.
    const double bound = 0.999 * std::sqrt(xx * yy);
    xy = std::clamp(xy, -bound, bound);
    return {xx, yy, xy};
}

double leanNdf(const LeanMoments& moments, double exponent, const glm::dvec3& halfVector) {
    if (halfVector.z <= 0) return 0;
    const glm::dvec3 sigma = leanCovariance(moments, exponent);
    const double det = sigma.x * sigma.y - sigma.z * sigma.z;
    const glm::dvec2 d = glm::dvec2(halfVector.x, halfVector.y) / halfVector.z - moments.mean;
    // dᵀ Σ⁻¹ d with Σ⁻¹ = [yy, −xy; −xy, xx] / det.
    const double q = (d.x * d.x * sigma.y - 2.0 * d.x * d.y * sigma.z + d.y * d.y * sigma.x) / det;
    const double z2 = halfVector.z * halfVector.z;
    return std::exp(-0.5 * q) / (2.0 * std::numbers::pi * std::sqrt(det) * z2 * z2);
}

glm::dvec3 leanMeanNormal(const LeanMoments& moments) {
    return glm::normalize(glm::dvec3(moments.mean.x, moments.mean.y, 1.0));
}

} // namespace meso
