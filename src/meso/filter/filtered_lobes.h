// The specular lobes each normal-map representation shades with: the material's Blinn-Phong
// lobe convolved with the distribution of normals a texel covers. All are normal distribution
// functions D(h) normalized so that ∫ D(h) (axis·h)⁺ dω = 1 over the sphere (for the Gaussian of
// LEAN: ∫ over the slope plane = 1), so filtering moves energy around but never creates or
// loses it. The same formulas run in the renderer's shaders; these are the CPU reference.
//
// References:
//   M. Toksvig, "Mipmapping Normal Maps", journal of graphics tools 10(3) (2005): the length
//     |N̄| of the averaged normal gives the variance σ² = (1 − |N̄|) / |N̄| and the exponent
//     s' = f s with f = |N̄| / (|N̄| + s (1 − |N̄|)) (eq. 2–4).
//   C. Han et al., "Frequency Domain Normal Map Filtering", SIGGRAPH 2007: the Blinn-Phong lobe
//     as a vMF of concentration s, and vMF(κ₁) ⊛ vMF(κ₂) ≈ vMF(κ₁κ₂ / (κ₁ + κ₂)) (Sec. 5.2).
//   M. Olano, D. Baker, "LEAN Mapping", I3D 2010: the lobe as a Gaussian over slopes
//     h̃ = (h.x, h.y) / h.z with mean B and covariance M − B Bᵀ + σ₀² I (Sec. 3, eq. 3–5).
#pragma once

#include <meso/filter/vmf.h>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <span>

namespace meso {

// Normalized Blinn-Phong NDF about `axis` (unit): (s + 2) / (2π) · max(0, axis·h)^s.
double blinnPhongNdf(const glm::dvec3& axis, double exponent, const glm::dvec3& halfVector);

// Toksvig's factor f for an averaged normal of length `averageLength` (clamped to (0, 1]).
// f = 1 at length 1; the filtered exponent is f · exponent.
double toksvigFactor(double averageLength, double exponent);

// Toksvig's lobe: blinnPhongNdf about normalize(average) with exponent toksvigFactor · s.
// A zero average gives the flat Lambertian-like lobe of exponent 0 about +Z.
double toksvigNdf(const glm::dvec3& average, double exponent, const glm::dvec3& halfVector);

// The Blinn-Phong exponent of vMF(κ) ⊛ vMF(s): κ s / (κ + s) (Han et al. 2007).
double vmfConvolvedExponent(double concentration, double exponent);

// The mean of exp(s (n·h − 1)) (Blinn-Phong's pow(n·h, s) for large s) over normals
// n ~ vMF(μ, κ), in closed form: the product of two vMF lobes integrates over the sphere to
// κ sinh R / (R sinh κ) · e^−s with R = |κμ + s h|. The renderer's vmf technique shades each
// lobe with it (shaders/normal_filtering/filtered_lobes.glsl). μ and h unit, κ > 0, s > 0.
double vmfMeanBlinnPhong(const glm::dvec3& mu, double concentration, double exponent,
                         const glm::dvec3& halfVector);

// Σ_j weight_j · blinnPhongNdf(μ_j, vmfConvolvedExponent(κ_j, s), h) with κ_j from r_j.
double vmfMixtureNdf(std::span<const VmfLobe> lobes, double exponent, const glm::dvec3& halfVector);

// The per-axis slope variance of the Beckmann lobe that matches Blinn-Phong exponent s:
// σ₀² = 1 / (s + 2) (Beckmann m² = 2 / (s + 2), slope variance m² / 2 per axis).
double blinnPhongSlopeVariance(double exponent);

// LEAN's statistics of a texel: E[b] and E[b bᵀ] of the slopes b = (n.x, n.y) / n.z of the
// normals it covers (tangent space, +Z out of the surface). Normals are clamped to
// n.z ≥ kLeanMinZ first, so slopes stay finite (|b| ≤ 10 for grazing or back-facing normals).
inline constexpr double kLeanMinZ = 0.0995; // cos 84.3°, |b| ≤ 10
struct LeanMoments {
    glm::dvec2 mean{0, 0};      // E[b]
    glm::dvec3 second{0, 0, 0}; // E[bx²], E[by²], E[bx by]
};
LeanMoments leanMomentsOfNormal(const glm::dvec3& normal);

// The slope covariance LEAN shades with: M − B Bᵀ + σ₀² I, σ₀² = blinnPhongSlopeVariance(s),
// as (xx, yy, xy); negative variances from rounding are clamped to 0 before σ₀² is added.
glm::dvec3 leanCovariance(const LeanMoments& moments, double exponent);

// LEAN's NDF: N(h̃; B, Σ) / h.z⁴, the Gaussian density over slopes mapped to directions; 0 for
// h.z ≤ 0.
double leanNdf(const LeanMoments& moments, double exponent, const glm::dvec3& halfVector);

// The normal LEAN's mean slope stands for: normalize(B.x, B.y, 1).
glm::dvec3 leanMeanNormal(const LeanMoments& moments);

} // namespace meso
