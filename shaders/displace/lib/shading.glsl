// The height field's own normal and the checker albedo, shared by every displacement technique
// (ground truth included) so that their colour differences come only from where each finds
// the surface. Normal from the height map: central differences of height one texel apart,
// scaled to the layer's depth in texels, n_tangent = normalize(-dh/dx · k, dh/dy · k, 1) with
// texel y along -v (+Y green, "OpenGL" convention). The differences come from one bilinear
// fetch of the gradient texture (per-texel central differences, built beside the height map by
// src/meso/render/techniques/displacement.cpp): bilinear filtering is linear, so that fetch
// equals the difference of four bilinear height samples one texel apart, at a quarter of the
// fetches. The CPU twin is in src/meso_support/displace/inverse_displacement_eval.cpp.

#ifndef MESO_DISPLACE_SHADING_GLSL
#define MESO_DISPLACE_SHADING_GLSL

#include "displace/lib/layer.glsl"

// RG32F, linear, repeat: (h(i+1, j) - h(i-1, j)) / 2 and (h(i, j+1) - h(i, j-1)) / 2, i along
// texel x and j along texel y (image rows), stored in GL rows as the height map is.
layout(binding = MESO_TEXTURE_HEIGHT_GRADIENT) uniform sampler2D uHeightGradient;

// The tangent-space normal of the height field at a texel-space point; `depthTexels` is the
// layer depth in texels (height scale / mesh units per texel).
vec3 heightFieldNormal(vec2 texel, float depthTexels) {
    MESO_COUNT_FETCH();
    vec2 dh = textureLod(uHeightGradient, texelToUv(texel), 0.0).rg * depthTexels;
    return normalize(vec3(-dh.x, dh.y, 1.0)); // dh.y along texel y, i.e. along -v
}

// An 8 × 8-texel checker: makes texture-coordinate errors visible.
vec3 checkerAlbedo(vec2 texel) {
    ivec2 cell = ivec2(floor(texel / 8.0));
    return ((cell.x + cell.y) & 1) == 0 ? vec3(0.85, 0.8, 0.7) : vec3(0.35, 0.4, 0.5);
}

#endif
