#version 450
// Normals from the height map (the same shading as every technique); the geometry is real.
#include "displace/lib/surface.glsl"

layout(location = 0) in vec3 tNormal;
layout(location = 1) in vec2 tUv;
layout(location = 2) in vec4 tTangent;

void main() {
    vec3 n = normalize(tNormal);
    vec3 t = tTangent.xyz;
    vec3 b = tTangent.w * cross(n, t);
    LayerGradients g = LayerGradients(dFdx(tUv), dFdy(tUv));
    vec2 texel = uvToTexel(tUv);
    shadeSurfacePoint(vec3(texel, layerDepth(texel, g)), t, b, n,
                      uHeightScale / uMeshUnitsPerTexel, false, vec2(0.0), g);
}
