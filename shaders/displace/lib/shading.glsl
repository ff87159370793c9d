// The height field's own normal and the checker albedo, shared by every displacement technique
// (ground truth included) so that their colour differences come only from where each finds
// the surface. Normal from the height map: central differences of height one texel apart,
// scaled to the layer's depth in texels, n_tangent = normalize(-dh/dx · k, dh/dy · k, 1) with
// texel y along -v (+Y green, "OpenGL" convention). The CPU twin is in
// src/meso/displace/inverse_displacement_eval.cpp.

#ifndef MESO_DISPLACE_SHADING_GLSL
#define MESO_DISPLACE_SHADING_GLSL

#include "displace/lib/layer.glsl"

// The tangent-space normal of the height field at a texel-space point; `depthTexels` is the
// layer depth in texels (height scale / mesh units per texel).
vec3 heightFieldNormal(vec2 texel, float depthTexels, LayerGradients g) {
    float hl = 1.0 - layerDepth(texel - vec2(1.0, 0.0), g);
    float hr = 1.0 - layerDepth(texel + vec2(1.0, 0.0), g);
    float hu = 1.0 - layerDepth(texel - vec2(0.0, 1.0), g);
    float hd = 1.0 - layerDepth(texel + vec2(0.0, 1.0), g);
    float dhdx = 0.5 * (hr - hl) * depthTexels;
    float dhdy = 0.5 * (hd - hu) * depthTexels; // along texel y, i.e. along -v
    return normalize(vec3(-dhdx, dhdy, 1.0));
}

// An 8 × 8-texel checker: makes texture-coordinate errors visible.
vec3 checkerAlbedo(vec2 texel) {
    ivec2 cell = ivec2(floor(texel / 8.0));
    return ((cell.x + cell.y) & 1) == 0 ? vec3(0.85, 0.8, 0.7) : vec3(0.35, 0.4, 0.5);
}

#endif
