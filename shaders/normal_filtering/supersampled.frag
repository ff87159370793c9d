#version 450 core
// normal-filtering technique 'supersampled', fragment stage: the ground truth the filtered
// techniques are judged against. The pixel's footprint in UV (from the derivatives, taken
// before the loop) is covered by n x n full-resolution normal-map samples (level 0, explicit
// LOD: derivatives inside loops are undefined), each lit with lib/lighting.glsl's model, then
// averaged. technique.values[0].x = n (samples per axis).
#include "lib/lighting.glsl"
#include "lib/maps.glsl"

in vec3 vLightTangent;
in vec3 vViewTangent;
in vec2 vUv;
layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

void main() {
    const float distance = length(vLightTangent);
    const vec3 l = vLightTangent / distance, v = normalize(vViewTangent);
    const vec2 dx = dFdx(vUv), dy = dFdy(vUv);
    const vec3 albedo = albedoAt(vUv);
    const float gloss = glossAt(vUv), attenuation = lightAttenuation(distance);
    const int n = max(int(technique.values[0].x), 1);
    vec3 sum = vec3(0.0);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const vec2 offset = (vec2(i, j) + 0.5) / float(n) - 0.5;
            const vec2 uv = vUv + offset.x * dx + offset.y * dy;
            const vec3 normal = normalize(textureLod(uNormalMap, uv, 0.0).xyz * 2.0 - 1.0);
            sum += shade(normal, l, v, albedo, gloss, attenuation);
        }
    oColor = vec4(sum / float(n * n), 1.0);
}
