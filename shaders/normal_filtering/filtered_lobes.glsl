// Filtered specular lobes for the normal-filtering techniques (Toksvig 2005, Olano & Baker
// 2010, Han et al. 2007). src/meso/filter/filtered_lobes.h holds the CPU side: the same
// distributions as normalized NDFs for the CPU reference bench, and vmfMeanBlinnPhong, the
// closed form vmfLobe below evaluates.
// The truth they approximate is `supersampled`: the mean over a pixel's normals n of
// lib/lighting.glsl's Blinn-Phong lobe pow(n.h, s). Each function below returns that mean for
// the distribution a texel stores, in the same units, so an unfiltered texel (one normal) gives
// pow(n.h, s) and a filtered one keeps the reflected energy in a wider, lower lobe.
// The chain's textures sit at the units MESO_TEXTURE_FILTERED_0 .. 3 of bindings.h, uploaded with
// the normal map's row order, so they are sampled with the mesh's UVs like the maps; the first is
// declared here, the others by the techniques that use them (their types differ).
#include "lib/lighting.glsl"
#include "normal_filtering/footprint.glsl"

layout(binding = MESO_TEXTURE_FILTERED_0) uniform sampler2D uFiltered0;

const float kPi = 3.14159265358979;

float materialExponent(float gloss) { return max(material.shininess * gloss, 1.0); }

// Toksvig: exponent e = f s, f = |N| / (|N| + s (1 - |N|)), and his energy factor
// (1 + e) / (1 + s) (Toksvig 2005, eq. 4-5): the mean of pow(n.h, s) over normals whose
// average is N.
float toksvigLobe(vec3 average, vec3 h, float s) {
    const float len = max(length(average), 1e-6);
    const float e = max(len / (len + s * (1.0 - len)) * s, 1e-3);
    const float c = dot(average / len, h);
    return c > 0.0 ? (1.0 + e) / (1.0 + s) * pow(c, e) : 0.0;
}

// The concentration of a vMF lobe whose mean resultant length is r = 1 - spread (Banerjee et al.
// 2005, eq. 4.4), r (3 - r^2) / (1 - r^2) with 1 - r^2 = spread (2 - spread), so that r near 1
// keeps its precision; r is clamped below 1, so a single normal is a lobe of kappa ~ 1e5.
float vmfConcentrationOfSpread(float spread) {
    const float sc = clamp(spread, 1e-5, 1.0 - 1e-6);
    const float r = 1.0 - sc;
    return r * (3.0 - r * r) / (sc * (2.0 - sc));
}

// The mean of exp(s (n.h - 1)) ~ pow(n.h, s) over normals n ~ vMF(mu, kappa). The product of
// two vMF lobes integrates in closed form (the convolution Han et al. 2007 approximate by
// vMF(kappa s / (kappa + s))):
//   kappa sinh(R) / (R sinh(kappa)) e^-s,  R = |kappa mu + s h|,
// written with R - kappa = (s^2 + 2 kappa s mu.h) / (R + kappa) so that float keeps it exact.
// The factor (1 - e^-2R) / (1 - e^-2kappa) is 1 to float precision once both exponents pass
// 2 * 9 (R >= kappa here when mu.h >= 0): then two of the three exp calls are skipped, by a
// branch rather than a select, so that SIMD lanes that all hold sharp lobes skip them.
float vmfLobe(vec3 mu, float kappa, vec3 h, float s) {
    const float R = length(kappa * mu + s * h);
    const float excess = (s * s + 2.0 * kappa * s * dot(mu, h)) / (R + kappa) - s;
    float tails = 1.0;
    if (min(R, kappa) < 9.0) tails = (1.0 - exp(-2.0 * R)) / (1.0 - exp(-2.0 * kappa));
    return kappa / R * exp(excess) * tails;
}

// LEAN: Gaussian over slopes with mean b and covariance M - b b^T + I / (s + 2) (Olano & Baker
// 2010; the Beckmann lobe matching Blinn-Phong, blinnPhongSlopeVariance on the CPU), mapped to
// directions (/ h.z^4) and scaled by 2 pi / (s + 2), so that one normal gives pow(n.h, s)'s peak
// and the mean of the lobe over normals whose slopes are Gaussian keeps its energy.
float leanLobe(vec2 b, vec3 second, vec3 h, float s) {
    if (h.z <= 0.0) return 0.0;
    const float base = 1.0 / (s + 2.0);
    const float sxx = max(second.x - b.x * b.x, 0.0) + base;
    const float syy = max(second.y - b.y * b.y, 0.0) + base;
    const float bound = 0.999 * sqrt(sxx * syy);
    const float sxy = clamp(second.z - b.x * b.y, -bound, bound);
    const float det = sxx * syy - sxy * sxy;
    const vec2 d = h.xy / h.z - b;
    const float q = (d.x * d.x * syy - 2.0 * d.x * d.y * sxy + d.y * d.y * sxx) / det;
    const float z2 = h.z * h.z;
    const float ndf = exp(-0.5 * q) / (2.0 * kPi * sqrt(det) * z2 * z2);
    return ndf * 2.0 * kPi / (s + 2.0);
}

// lib/lighting.glsl's colour with a given diffuse cosine and specular lobe; the highlight is
// zero where the light is below the surface (l.z <= 0 in tangent space).
vec3 shadeFiltered(float diffuseCosine, float lobe, vec3 l, vec3 albedo, float attenuation) {
    return albedo * material.ambient +
           frame.lightColor.rgb * attenuation *
               (albedo * max(diffuseCosine, 0.0) + material.specular.rgb * (l.z > 0.0 ? lobe : 0.0));
}
