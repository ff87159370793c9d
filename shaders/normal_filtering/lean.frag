#version 450 core
// normal-filtering technique 'lean', fragment stage: the slope moments of the filtered chain
// (src/meso/filter/normal_mips.h) over the pixel's footprint (normal_filtering/footprint.glsl),
// shaded with LEAN's anisotropic Gaussian (normal_filtering/filtered_lobes.glsl). L and V come
// in tangent space from normal_tangent_light/normal_tangent_light.vert.
#include "lib/maps.glsl"
#include "normal_filtering/filtered_lobes.glsl"

layout(binding = MESO_TEXTURE_FILTERED_1) uniform sampler2D uFiltered1;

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
    // Texture 0: E[bx], E[by], E[bx^2], E[by^2]; texture 1: E[bx by]; b = n.xy / n.z. Moments
    // are linear, so they filter.
    const vec4 m = sampleFootprint(uFiltered0, f);
    const float mxy = sampleFootprint(uFiltered1, f).r;
    const vec3 meanNormal = normalize(vec3(m.xy, 1.0));
    oColor = vec4(shadeFiltered(dot(meanNormal, l), leanLobe(m.xy, vec3(m.zw, mxy), h, s), l,
                                albedoAt(vUv), lightAttenuation(distance)),
                  1.0);
}
