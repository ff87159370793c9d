#version 450 core
// 'tessellation' and 'ground-truth': the geometry is real; normals from the height map, shaded
// as every displacement technique is (displace/lib/surface.glsl), in the base surface's
// unnormalized frame (derivatives of the undisplaced position), as the per-pixel methods do.
#include "displace/lib/surface.glsl"

in vec3 tPositionObject;
in vec3 tBaseObject;
in vec3 tNormal;
in vec2 tUv;
in vec4 tTangent;

void main() {
    vec3 n = normalize(tNormal);
    vec3 dp1 = dFdx(tBaseObject), dp2 = dFdy(tBaseObject);
    vec2 duv1 = dFdx(tUv), duv2 = dFdy(tUv);
    float det = duv1.x * duv2.y - duv1.y * duv2.x;
    if (abs(det) < 1e-20) det = 1e-20;
    vec3 dPdu = (dp1 * duv2.y - dp2 * duv1.y) / det;
    vec3 dPdv = (dp2 * duv1.x - dp1 * duv2.x) / det;
    float meshUnitsPerTexel = 0.5 * (length(dPdu) / layerSize().x + length(dPdv) / layerSize().y);
    LayerGradients g = LayerGradients(vec2(0.0), vec2(0.0)); // base level, as the marches
    vec2 texel = uvToTexel(tUv);
    shadeSurfacePoint(vec3(texel, layerDepth(texel, g)), tPositionObject, dPdu, dPdv, n,
                      heightScale() / meshUnitsPerTexel, false, vec2(0.0), g);
}
