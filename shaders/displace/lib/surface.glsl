// Shades a found surface point the same way for every technique, and writes the hit buffer the
// benchmark reads (location 1: texel.xy unwrapped, layer depth, 1).

#ifndef MESO_DISPLACE_SURFACE_GLSL
#define MESO_DISPLACE_SURFACE_GLSL

#include "displace/lib/params.glsl"
#include "displace/lib/shading.glsl"
#include "displace/lib/shadow.glsl"

#ifndef MESO_BINDING_ALBEDO
#define MESO_BINDING_ALBEDO 6
#endif
layout(binding = MESO_BINDING_ALBEDO) uniform sampler2D uAlbedo; // sRGB, decoded by the sampler

layout(location = 0) out vec4 fragColor;
layout(location = 1) out vec4 fragHit;

// `tangentU`, `tangentV`: the base surface's directions of +u and +v (any length), `n` its
// normal; `towardLightSlope`: texel offset per unit of depth climbed towards the light.
void shadeSurfacePoint(vec3 hit, vec3 tangentU, vec3 tangentV, vec3 n, float layerDepthTexels,
                       bool shadowed, vec2 towardLightSlope, LayerGradients g) {
    vec3 t = normalize(tangentU - n * dot(n, tangentU));
    vec3 b = normalize(tangentV - n * dot(n, tangentV) - t * dot(t, tangentV));
    vec3 nt = heightFieldNormal(hit.xy, layerDepthTexels, g);
    vec3 normal = normalize(t * nt.x + b * nt.y + n * nt.z);
    vec3 l = normalize(uTowardLightObject.xyz);
    float visibility = 1.0;
    if (shadowed && dot(n, l) > 0.0 && uShadowMode != 0) {
        visibility = uShadowMode == 1
                         ? lightVisibilityHard(hit.xy, hit.z, towardLightSlope, uShadowSteps, g)
                         : lightVisibilitySoft(hit.xy, hit.z, towardLightSlope, uShadowSteps,
                                               uSoftness, g);
    }
    vec3 albedo = uUseChecker != 0 ? checkerAlbedo(hit.xy)
                                   : textureGrad(uAlbedo, texelToUv(hit.xy), g.dx, g.dy).rgb;
    fragColor = vec4(shadeLambert(albedo, normal, l, visibility), 1.0);
    fragHit = vec4(hit, 1.0);
}

#endif
