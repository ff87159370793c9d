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

in vec3 vPositionObject;
in vec3 vNormalObject;
in vec2 vUv;

void main() {
    vec3 n = normalize(vNormalObject);
    vec3 dirObject = normalize(vPositionObject - eyeObject());
    vec3 dp1 = dFdx(vPositionObject), dp2 = dFdy(vPositionObject);
    vec2 duv1 = dFdx(vUv), duv2 = dFdy(vUv);
    float det = duv1.x * duv2.y - duv1.y * duv2.x;
    if (abs(det) < 1e-20) det = 1e-20;
    vec3 dPdu = (dp1 * duv2.y - dp2 * duv1.y) / det;
    vec3 dPdv = (dp2 * duv1.x - dp1 * duv2.x) / det;
    // The march samples the base level (explicit zero gradients): the surface it intersects is
    // then the one the geometry displaces by, whatever the view's minification. Colour reads
    // (albedo, gloss) use the real gradients.
    LayerGradients g = LayerGradients(vec2(0.0), vec2(0.0));
    float meshUnitsPerTexel = 0.5 * (length(dPdu) / layerSize().x + length(dPdv) / layerSize().y);

    float lod = displacementLodFactor(distance(vPositionObject, eyeObject()), lodStart(), lodEnd());
    float scale = max(heightScale() * lod, 1e-6);
    vec2 entry = uvToTexel(vUv);
    vec3 hit = vec3(entry, 0.0);
    LayerRay ray = layerRayFromFrame(entry, dirObject, dPdu, dPdv, n, scale);
    if (scale > 1e-6) {
        int steps = adaptiveStepCount(ray.cosTheta, minSteps(), maxSteps());
#if MESO_METHOD == 1
        hit = marchParallax(ray, g);
#elif MESO_METHOD == 2
        hit = marchSteep(ray, steps, g);
#elif MESO_METHOD == 3
        hit = marchPom(ray, steps, g);
#elif MESO_METHOD == 4
        hit = marchRelief(ray, steps, binarySteps(), g);
#elif MESO_METHOD == 5
        hit = marchMaxMip(ray, maxIterations());
#else
#error "MESO_METHOD must be 1 to 5"
#endif
    }
    // Depth d lies d / c units along the unit view direction, c being the direction's depth
    // component in layer units (layerRayFromFrame's decomposition). Parallax's point is not on
    // the ray; its depth is taken along the normal instead.
    float c = (inverse(mat3(dPdu, dPdv, -n * scale)) * dirObject).z;
#if MESO_METHOD == 1
    vec3 pointObject = vPositionObject - n * (hit.z * scale);
#else
    vec3 pointObject = vPositionObject + dirObject * (hit.z / max(c, 1e-6));
#endif
    // Towards the light: the light ray descending to the hit, reversed.
    vec3 l = normalize(frame.lightObject.xyz - pointObject);
    LayerRay lightRay = layerRayFromFrame(hit.xy, -l, dPdu, dPdv, n, scale);
    shadeSurfacePoint(hit, pointObject, dPdu, dPdv, n, scale / meshUnitsPerTexel, scale > 1e-6,
                      -lightRay.slope, g);
    gl_FragDepth = correctDepth() ? windowDepth(pointObject) : gl_FragCoord.z;
}
