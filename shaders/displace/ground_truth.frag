#version 450
// Shades the dense mesh with the same function as every other technique. The surface point is
// the interpolated uv; its layer depth is 1 - h there (the mesh interpolates the texel heights
// linearly, the per-pixel methods bilinearly: they agree at texel centres and cell edges).
#include "displace/lib/surface.glsl"

layout(location = 0) in vec3 vNormalObject;
layout(location = 1) in vec2 vUv;
layout(location = 2) in vec4 vTangent;

void main() {
    vec3 n = normalize(vNormalObject);
    vec3 t = vTangent.xyz;
    vec3 b = vTangent.w * cross(n, t); // MikkTSpace: bitangent = w · cross(N, T)
    LayerGradients g = LayerGradients(dFdx(vUv), dFdy(vUv));
    vec2 texel = uvToTexel(vUv);
    float depth = layerDepth(texel, g);
    shadeSurfacePoint(vec3(texel, depth), t, b, n, uHeightScale / uMeshUnitsPerTexel, false,
                      vec2(0.0), g);
}
