// Von Mises–Fisher lobes on the unit sphere S², and their fitting to a set of normals: one lobe
// by maximum likelihood, a mixture of up to four by expectation–maximization.
//
// References:
//   C. Han, B. Sun, R. Ramamoorthi, E. Grinspun, "Frequency Domain Normal Map Filtering",
//     ACM TOG 26(3) (SIGGRAPH 2007): the normal distribution of a texel as a vMF mixture,
//     fitted by EM (Sec. 4), and the vMF ⊛ vMF convolution used for shading (Sec. 5).
//   A. Banerjee, I. Dhillon, J. Ghosh, S. Sra, "Clustering on the Unit Hypersphere using von
//     Mises-Fisher Distributions", JMLR 6 (2005): the EM updates (Sec. 4) and the closed-form
//     concentration estimate κ ≈ r (3 − r²) / (1 − r²) (eq. 4.4), refined here by Newton steps
//     on the exact ML equation A₃(κ) = coth κ − 1/κ = r.
//   A. Wood, "Simulation of the von Mises Fisher distribution", Comm. Stat. 23(1) (1994):
//     sampling (used by the tests).
#pragma once

#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace meso {

// Concentrations are clamped to this range: κ = 1e5 is a lobe about 0.2° wide, finer than any
// 16-bit normal map resolves; κ = 1e-4 is a near-uniform sphere.
inline constexpr double kMinConcentration = 1e-4;
inline constexpr double kMaxConcentration = 1e5;

// One vMF lobe in a mixture: density weight · κ / (4π sinh κ) · exp(κ μ·n) over the sphere.
struct VmfLobe {
    float weight = 0;                 // mixture weight α, the lobes of a texel sum to 1
    glm::vec3 meanDirection{0, 0, 1}; // μ, unit length
    float meanLength = 1; // r = |E[n]| under the lobe, in [0, 1]; κ = vmfConcentration(r)
};

// A₃(κ) = coth κ − 1/κ: the mean resultant length r of a vMF lobe of concentration κ.
double vmfMeanLength(double concentration);

// The inverse of vmfMeanLength (the ML concentration estimate of samples whose mean vector has
// length r): Banerjee's closed form, then Newton steps to |A₃(κ) − r| < 1e-10. r ≤ 0 gives
// kMinConcentration, r ≥ A₃(kMaxConcentration) gives kMaxConcentration.
double vmfConcentration(double meanLength);

// log of the vMF density at cosine t = μ·n: log(κ / (2π (1 − e^{−2κ}))) + κ (t − 1), stable for
// every κ in [kMinConcentration, kMaxConcentration].
double vmfLogDensity(double concentration, double cosine);

// Fits a mixture of at most `lobeCount` (1..4) vMF lobes to unit `normals` with non-negative
// `weights` (same length; empty weights: all 1) by `iterations` EM steps.
// Initialization is deterministic: the first mean is the normalized mean of the samples, each
// further one the sample farthest (lowest maximum cosine) from the means chosen so far; a lobe
// is only added while that sample lies more than 1e-4 rad away. With one lobe the fit is the
// closed-form ML estimate (no EM). Lobes that lose all responsibility get weight 0. The result
// always has `lobeCount` entries, sorted by decreasing weight (unused ones: weight 0, copying the
// first lobe's direction), so textures of lobes stay aligned.
// Degenerate input: no samples or zero total weight gives one lobe along +Z with r = 1.
std::vector<VmfLobe> fitVmfMixture(std::span<const glm::vec3> normals,
                                   std::span<const float> weights, int lobeCount, int iterations);

} // namespace meso
