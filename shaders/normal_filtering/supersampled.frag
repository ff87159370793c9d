#version 450 core
// normal-filtering technique 'supersampled', fragment stage: the ground truth the filtered
// techniques are judged against. The pixel's footprint in UV (the parallelogram of the
// derivatives, taken before the loop) is covered by a grid of full-resolution normal-map
// samples (level 0, explicit LOD: derivatives inside loops are undefined), two per texel along
// each axis of the footprint, between 2 and the parameter "samples" per axis; each
// sample is lit with lib/lighting.glsl's model, then the pixel is their mean (a box filter).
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
    const vec2 size = vec2(textureSize(uNormalMap, 0));
    const int most = max(int(techniqueParameter(MESO_PARAM_SAMPLES)), 2);
    const int nx = clamp(int(ceil(2.0 * length(dx * size))), 2, most);
    const int ny = clamp(int(ceil(2.0 * length(dy * size))), 2, most);
    vec3 sum = vec3(0.0);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const vec2 offset = (vec2(i, j) + 0.5) / vec2(nx, ny) - 0.5;
            const vec2 uv = vUv + offset.x * dx + offset.y * dy;
            const vec3 normal = normalTangentLodAt(uv, 0.0);
            sum += shade(normal, l, v, albedo, gloss, attenuation);
        }
    oColor = vec4(sum / float(nx * ny), 1.0);
}
