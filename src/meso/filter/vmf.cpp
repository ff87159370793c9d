// vMF algebra and EM after Banerjee et al. 2005 and Han et al. 2007 (see vmf.h).
#include <meso/filter/vmf.h>

#include <meso/core/check.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace meso {

namespace {

// coth κ − 1/κ with the series κ/3 − κ³/45 near 0, where the difference cancels.
double a3(double k) {
    if (k < 1e-3) return k / 3.0 - k * k * k / 45.0;
    const double e = std::exp(-2.0 * k);
    return (1.0 + e) / (1.0 - e) - 1.0 / k;
}

// dA₃/dκ = 1/κ² − 1/sinh²κ, with 1/sinh²κ = 4 e^{−2κ} / (1 − e^{−2κ})².
double a3Derivative(double k) {
    if (k < 1e-3) return 1.0 / 3.0 - k * k / 15.0;
    const double e = std::exp(-2.0 * k);
    return 1.0 / (k * k) - 4.0 * e / ((1.0 - e) * (1.0 - e));
}

glm::dvec3 toDouble(const glm::vec3& v) { return {v.x, v.y, v.z}; }

} // namespace

double vmfMeanLength(double concentration) { return a3(std::max(concentration, 0.0)); }

double vmfConcentration(double meanLength) {
    const double r = meanLength;
    if (r <= a3(kMinConcentration)) return kMinConcentration;
    if (r >= a3(kMaxConcentration)) return kMaxConcentration;
    // Banerjee et al. 2005, eq. 4.4 for d = 3.
    double k = r * (3.0 - r * r) / (1.0 - r * r);
    for (int i = 0; i < 50; ++i) {
        const double f = a3(k) - r;
        if (std::abs(f) < 1e-10) break;
        // A₃ is increasing and concave, so a Newton step from either side lands at or above
        // the root; halving guards the rare step that would leave (0, ∞).
        double next = k - f / a3Derivative(k);
        if (!(next > 0)) next = k * 0.5;
        k = next;
    }
    return std::clamp(k, kMinConcentration, kMaxConcentration);
}

double vmfLogDensity(double concentration, double cosine) {
    const double k = concentration;
    // κ / (4π sinh κ) e^{κ t} = κ / (2π (1 − e^{−2κ})) e^{κ (t − 1)}; -expm1(-2κ) = 1 − e^{−2κ}.
    return std::log(k / (2.0 * std::numbers::pi * -std::expm1(-2.0 * k))) + k * (cosine - 1.0);
}

std::vector<VmfLobe> fitVmfMixture(std::span<const glm::vec3> normals,
                                   std::span<const float> weights, int lobeCount, int iterations) {
    MESO_CHECK(lobeCount >= 1 && lobeCount <= 4, "lobe count must be in 1..4");
    MESO_CHECK(weights.empty() || weights.size() == normals.size(),
               "weights must be empty or one per normal");
    MESO_CHECK(iterations >= 0, "iterations must be non-negative");
    const size_t n = normals.size();
    auto weightOf = [&](size_t i) { return weights.empty() ? 1.0 : double(weights[i]); };

    std::vector<VmfLobe> result(static_cast<size_t>(lobeCount));
    glm::dvec3 sum(0.0);
    double total = 0;
    for (size_t i = 0; i < n; ++i) sum += weightOf(i) * toDouble(normals[i]), total += weightOf(i);
    const double sumLength = glm::length(sum);
    if (total <= 0 || sumLength <= 0) {
        for (VmfLobe& lobe : result) lobe.weight = 0;
        result[0].weight = 1;
        return result;
    }
    const glm::dvec3 meanDirection = sum / sumLength;
    const double meanLength = std::min(1.0, sumLength / total);

    // Initialization: farthest-point means.
    std::vector<glm::dvec3> means{meanDirection};
    std::vector<double> nearest(n);
    for (size_t i = 0; i < n; ++i) nearest[i] = glm::dot(meanDirection, toDouble(normals[i]));
    const double separatedCosine = std::cos(1e-4);
    while (int(means.size()) < lobeCount) {
        size_t farthest = n;
        double lowest = separatedCosine;
        for (size_t i = 0; i < n; ++i)
            if (weightOf(i) > 0 && nearest[i] < lowest) lowest = nearest[i], farthest = i;
        if (farthest == n) break;
        const glm::dvec3 m = glm::normalize(toDouble(normals[farthest]));
        means.push_back(m);
        for (size_t i = 0; i < n; ++i)
            nearest[i] = std::max(nearest[i], glm::dot(m, toDouble(normals[i])));
    }
    const int active = int(means.size());
    std::array<double, 4> alpha{}, kappa{}, length{};
    for (int j = 0; j < active; ++j) {
        alpha[size_t(j)] = 1.0 / active;
        length[size_t(j)] = meanLength;
        kappa[size_t(j)] = vmfConcentration(meanLength);
    }
    // A single lobe is the closed-form ML fit; EM only runs for mixtures.
    if (active > 1) {
        // Start every lobe at least moderately concentrated: the global spread would make
        // lobes at distinct means overlap so much that EM needs many steps to separate them.
        for (int j = 0; j < active; ++j) kappa[size_t(j)] = std::max(kappa[size_t(j)], 10.0);
        std::array<double, 4> logP{};
        for (int step = 0; step < iterations; ++step) {
            std::array<double, 4> responsibilitySum{};
            std::array<glm::dvec3, 4> vectorSum{};
            std::array<double, 4> logNorm{};
            for (int j = 0; j < active; ++j)
                logNorm[size_t(j)] = alpha[size_t(j)] > 0 ? std::log(alpha[size_t(j)]) +
                                                                vmfLogDensity(kappa[size_t(j)], 1.0)
                                                          : 0;
            for (size_t i = 0; i < n; ++i) {
                const double w = weightOf(i);
                if (w <= 0) continue;
                const glm::dvec3 x = toDouble(normals[i]);
                double largest = -1e300;
                for (int j = 0; j < active; ++j) {
                    const size_t jj = size_t(j);
                    logP[jj] = alpha[jj] > 0
                                   ? logNorm[jj] + kappa[jj] * (glm::dot(means[jj], x) - 1.0)
                                   : -1e300;
                    largest = std::max(largest, logP[jj]);
                }
                double normalizer = 0;
                for (int j = 0; j < active; ++j)
                    normalizer +=
                        logP[size_t(j)] > -1e299 ? std::exp(logP[size_t(j)] - largest) : 0;
                for (int j = 0; j < active; ++j) {
                    const size_t jj = size_t(j);
                    if (logP[jj] <= -1e299) continue;
                    const double gamma = w * std::exp(logP[jj] - largest) / normalizer;
                    responsibilitySum[jj] += gamma;
                    vectorSum[jj] += gamma * x;
                }
            }
            for (int j = 0; j < active; ++j) {
                const size_t jj = size_t(j);
                const double vectorLength = glm::length(vectorSum[jj]);
                if (responsibilitySum[jj] <= 1e-12 * total || vectorLength <= 0) {
                    alpha[jj] = 0;
                    continue;
                }
                alpha[jj] = responsibilitySum[jj] / total;
                means[jj] = vectorSum[jj] / vectorLength;
                length[jj] = std::min(1.0, vectorLength / responsibilitySum[jj]);
                kappa[jj] = vmfConcentration(length[jj]);
            }
        }
    }
    std::array<int, 4> order{0, 1, 2, 3};
    std::stable_sort(order.begin(), order.begin() + active,
                     [&](int a, int b) { return alpha[size_t(a)] > alpha[size_t(b)]; });
    for (int j = 0; j < lobeCount; ++j) {
        VmfLobe& lobe = result[size_t(j)];
        if (j < active && alpha[size_t(order[size_t(j)])] > 0) {
            const size_t o = size_t(order[size_t(j)]);
            lobe.weight = float(alpha[o]);
            lobe.meanDirection = glm::vec3(means[o]);
            lobe.meanLength = float(length[o]);
        } else {
            lobe.weight = 0;
            lobe.meanDirection = result[0].meanDirection;
            lobe.meanLength = result[0].meanLength;
        }
    }
    return result;
}

} // namespace meso
