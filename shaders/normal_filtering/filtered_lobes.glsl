// Filtered specular lobes for the normal-filtering techniques, the GLSL twin of
// src/meso/filter/filtered_lobes.cpp (Toksvig 2005, Olano & Baker 2010, Han et al. 2007).
// Each lobe is the normalized one divided by Blinn-Phong's normalization (s + 2) / (2 pi), so
// that an unfiltered texel (one normal) gives lib/lighting.glsl's pow(N.H, s) exactly and a
// filtered one keeps the same reflected energy with a wider, lower lobe.
// The filtered textures sit at units MESO_FILTER_TEXTURE_0 .. 3 (4 .. 7, after the four maps of
// src/meso/render/bindings.h; the C++ side is kFilterTextureFirst in
// src/meso/render/techniques/normal_filtering.cpp). They are uploaded with the normal map's row
// order, so they are sampled with the mesh's UVs like the maps.
#include "lib/lighting.glsl"

#define MESO_FILTER_TEXTURE_0 4
layout(binding = MESO_FILTER_TEXTURE_0 + 0) uniform sampler2D uFiltered0;
layout(binding = MESO_FILTER_TEXTURE_0 + 1) uniform sampler2D uFiltered1;
layout(binding = MESO_FILTER_TEXTURE_0 + 2) uniform sampler2D uFiltered2;
layout(binding = MESO_FILTER_TEXTURE_0 + 3) uniform sampler2D uFiltered3;

const float kPi = 3.14159265358979;

float materialExponent(float gloss) { return max(material.shininess * gloss, 1.0); }

// Normalized Blinn-Phong of exponent e relative to exponent s: (e + 2) / (s + 2) (n.h)^e.
float relativeLobe(float cosine, float e, float s) {
    return cosine > 0.0 ? (e + 2.0) / (s + 2.0) * pow(cosine, e) : 0.0;
}

// Toksvig: exponent f s with f = |N| / (|N| + s (1 - |N|)).
float toksvigLobe(vec3 average, vec3 h, float s) {
    const float len = max(length(average), 1e-6);
    const float e = max(len / (len + s * (1.0 - len)) * s, 1e-3);
    return relativeLobe(dot(average / len, h), e, s);
}

// vMF lobe of mean vector r mu: kappa from Banerjee et al.'s closed form, exponent
// kappa s / (kappa + s) (vMF convolved with the Blinn-Phong lobe taken as vMF(s)).
float vmfLobe(vec3 meanVector, vec3 h, float s) {
    const float r = min(length(meanVector), 0.99999);
    if (r < 1e-6) return 0.0;
    const float kappa = r * (3.0 - r * r) / (1.0 - r * r);
    return relativeLobe(dot(meanVector / r, h), kappa * s / (kappa + s), s);
}

// LEAN: Gaussian over slopes with mean b and covariance M - b b^T + I / (s + 2), mapped to
// directions (D = N(h.xy / h.z) / h.z^4), relative to Blinn-Phong's normalization.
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
