#version 450 core
// normal-filtering technique 'toksvig', fragment stage: the unnormalized average normal of the
// filtered chain (src/meso/filter/normal_mips.h) over the pixel's footprint
// (normal_filtering/footprint.glsl), shaded with Toksvig's widened lobe
// (normal_filtering/filtered_lobes.glsl). L and V come in tangent space from normal_tangent_light/normal_tangent_light.vert.
#include "lib/maps.glsl"
#include "normal_filtering/filtered_lobes.glsl"

in vec3 vLightTangent;
in vec3 vViewTangent;
in vec2 vUv;
layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

void main() {
    const Footprint f = footprintOf(vUv, dFdx(vUv), dFdy(vUv), vec2(textureSize(uFiltered0, 0)),
                                    techniqueParameter(MESO_PARAM_LOD_BIAS));
    const float distance = length(vLightTangent);
    const vec3 l = vLightTangent / distance, v = normalize(vViewTangent), h = normalize(l + v);
    const float s = materialExponent(glossAt(vUv));
    // RGB = 0.5 + 0.5 N, the unnormalized average normal (linear, so it filters).
    const vec3 average = sampleFootprint(uFiltered0, f).xyz * 2.0 - 1.0;
    oColor = vec4(shadeFiltered(dot(average, l), toksvigLobe(average, h, s), l, albedoAt(vUv),
                                lightAttenuation(distance)),
                  1.0);
}
