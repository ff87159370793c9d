// Shades a found surface point the same way for every displacement technique: the renderer's
// lighting model (lib/lighting.glsl) with the height field's normal, the albedo map (or the
// checker) read at the hit, and the light term scaled by the self-shadowing visibility.

#ifndef MESO_DISPLACE_SURFACE_GLSL
#define MESO_DISPLACE_SURFACE_GLSL

#include "displace/lib/params.glsl"
#include "displace/lib/shading.glsl"
#include "displace/lib/shadow.glsl"
#include "lib/lighting.glsl"

layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

// `hit`: texel.xy and layer depth; `pointObject`: the displaced point; `tangentU`, `tangentV`:
// the base surface's directions of +u and +v (any length), `n` its unit normal;
// `towardLightSlope`: texel offset per unit of depth climbed towards the light; `shadows`:
// whether this technique marches shadows (only for fragments facing the light).
void shadeSurfacePoint(vec3 hit, vec3 pointObject, vec3 tangentU, vec3 tangentV, vec3 n,
                       float layerDepthTexels, bool shadows, vec2 towardLightSlope,
                       LayerGradients g) {
    vec3 t = normalize(tangentU - n * dot(n, tangentU));
    vec3 b = normalize(tangentV - n * dot(n, tangentV) - t * dot(t, tangentV));
    vec3 nt = heightFieldNormal(hit.xy, layerDepthTexels);
    vec3 normal = normalize(t * nt.x + b * nt.y + n * nt.z);
    vec3 toLight = frame.lightObject.xyz - pointObject;
    float distanceToLight = length(toLight);
    vec3 l = toLight / distanceToLight;
    vec3 v = normalize(eyeObject() - pointObject);
    float visibility = 1.0;
    if (shadows && shadowMode() != 0 && dot(n, l) > 0.0) {
        visibility = shadowMode() == 1
                         ? lightVisibilityHard(hit.xy, hit.z, towardLightSlope, shadowSteps(), g)
                         : lightVisibilitySoft(hit.xy, hit.z, towardLightSlope, shadowSteps(),
                                               softness(), g);
    }
    vec2 uv = texelToUv(hit.xy);
    vec3 albedo = useChecker() ? checkerAlbedo(hit.xy) : albedoAt(uv);
    float gloss = glossAt(uv);
    oColor = vec4(shade(normal, l, v, albedo, gloss, lightAttenuation(distanceToLight) * visibility),
                  1.0);
    if (outputMode() == 1) oColor = vec4(hit.xy / layerSize(), hit.z, 1.0);
}

// Window depth of an object-space point (OpenGL's default [-1, 1] clip depth range).
float windowDepth(vec3 pointObject) {
    vec4 clip = modelViewProjection() * vec4(pointObject, 1.0);
    return clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);
}

#endif
