#version 450 core
// normal-filtering technique 'vmf', fragment stage: the filtered chain built from the normal map
// (src/meso/filter/normal_mips.h) sampled trilinearly, its lobe convolved with the material's
// (normal_filtering/filtered_lobes.glsl). L and V come in tangent space from normal/normal.vert.
#include "lib/maps.glsl"
#include "normal_filtering/filtered_lobes.glsl"

in vec3 vLightTangent;
in vec3 vViewTangent;
in vec2 vUv;
layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

void main() {
    const float distance = length(vLightTangent);
    const vec3 l = vLightTangent / distance, v = normalize(vViewTangent), h = normalize(l + v);
    const float s = materialExponent(glossAt(vUv));
    // Four lobes, one texture each: RGB = 0.5 + 0.5 r mu, A = weight. Hardware trilinear
    // filtering interpolates lobe parameters, as Han et al. 2007 do on the GPU.
    float diffuse = 0.0, lobe = 0.0;
    const vec4 lobes[4] = vec4[4](texture(uFiltered0, vUv), texture(uFiltered1, vUv),
                                  texture(uFiltered2, vUv), texture(uFiltered3, vUv));
    for (int j = 0; j < 4; ++j) {
        const vec3 meanVector = lobes[j].xyz * 2.0 - 1.0;
        diffuse += lobes[j].w * dot(meanVector, l);
        lobe += lobes[j].w * vmfLobe(meanVector, h, s);
    }
    oColor = vec4(shadeFiltered(diffuse, lobe, l, albedoAt(vUv), lightAttenuation(distance)), 1.0);
}
