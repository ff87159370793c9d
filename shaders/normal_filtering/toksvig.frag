#version 450 core
// normal-filtering technique 'toksvig', fragment stage: the filtered chain built from the normal map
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
    // RGB = 0.5 + 0.5 N, the unnormalized average normal.
    const vec3 average = texture(uFiltered0, vUv).xyz * 2.0 - 1.0;
    oColor = vec4(shadeFiltered(dot(average, l), toksvigLobe(average, h, s), l, albedoAt(vUv),
                                lightAttenuation(distance)),
                  1.0);
}
