// The fragment stage of the per-pixel methods; the technique file defines MESO_METHOD
// (1 parallax, 2 steep, 3 pom, 4 relief, 5 maxmip) before including this.
//
// The view ray is mapped into texture space with the unnormalized frame dP/du, dP/dv from
// screen-space derivatives of position and uv (exact on each planar triangle), never with a
// normalized TBN, whose lengths forget how many texels a mesh unit spans.

#include "displace/lib/params.glsl"
#include "displace/lib/march.glsl"
#include "displace/lib/lod.glsl"
#include "displace/lib/surface.glsl"

layout(location = 0) in vec3 vPositionObject;
layout(location = 1) in vec3 vNormalObject;
layout(location = 2) in vec2 vUv;

void main() {
    vec3 n = normalize(vNormalObject);
    vec3 dirObject = normalize(vPositionObject - uEyeObject.xyz);
    vec3 dp1 = dFdx(vPositionObject), dp2 = dFdy(vPositionObject);
    vec2 duv1 = dFdx(vUv), duv2 = dFdy(vUv);
    float det = duv1.x * duv2.y - duv1.y * duv2.x;
    if (abs(det) < 1e-20) det = 1e-20;
    vec3 dPdu = (dp1 * duv2.y - dp2 * duv1.y) / det;
    vec3 dPdv = (dp2 * duv1.x - dp1 * duv2.x) / det;
    LayerGradients g = LayerGradients(duv1, duv2);

    float lod = displacementLodFactor(distance(vPositionObject, uEyeObject.xyz), uLodStart,
                                      uLodEnd);
    float scale = uHeightScale * lod;
    vec2 entry = uvToTexel(vUv);
    vec3 hit = vec3(entry, 0.0);
    LayerRay ray = layerRayFromFrame(entry, dirObject, dPdu, dPdv, n, max(scale, 1e-6));
    if (scale > 1e-6) {
        int steps = adaptiveStepCount(ray.cosTheta, uMinSteps, uMaxSteps);
#if MESO_METHOD == 1
        hit = marchParallax(ray, g);
#elif MESO_METHOD == 2
        hit = marchSteep(ray, steps, g);
#elif MESO_METHOD == 3
        hit = marchPom(ray, steps, g);
#elif MESO_METHOD == 4
        hit = marchRelief(ray, steps, uBinarySteps, g);
#elif MESO_METHOD == 5
        hit = marchMaxMip(ray, uMaxIterations);
#else
#error "MESO_METHOD must be 1 to 5"
#endif
    }
    // Towards the light: the light ray descending to this point, reversed.
    vec3 l = normalize(uTowardLightObject.xyz);
    LayerRay lightRay = layerRayFromFrame(hit.xy, -l, dPdu, dPdv, n, max(scale, 1e-6));
    shadeSurfacePoint(hit, dPdu, dPdv, n, scale / uMeshUnitsPerTexel, scale > 1e-6,
                      -lightRay.slope, g);

    if (uCorrectDepth != 0) {
        // Depth d lies d / c units along the unit view direction, with c the direction's
        // depth component in layer units (layerRayFromFrame's decomposition).
        float c = (inverse(mat3(dPdu, dPdv, -n * max(scale, 1e-6))) * dirObject).z;
        vec3 displaced = vPositionObject + dirObject * (hit.z / max(c, 1e-6));
        vec4 clip = uModelViewProjection * vec4(displaced, 1.0);
        gl_FragDepth = clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);
    } else {
        gl_FragDepth = gl_FragCoord.z;
    }
}
