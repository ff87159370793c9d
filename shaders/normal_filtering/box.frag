#version 450 core
// normal-filtering technique 'box', fragment stage: conventional mip-mapping, the baseline the
// filtered techniques are judged against. The box chain (average, renormalize; the distribution
// of normals is lost) sampled over the pixel's footprint like the filtered techniques
// (normal_filtering/footprint.glsl), renormalized, and lit with lib/lighting.glsl's model.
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
    const vec3 normal = normalize(sampleFootprint(uFiltered0, f).xyz * 2.0 - 1.0);
    oColor = vec4(shade(normal, vLightTangent / distance, normalize(vViewTangent), albedoAt(vUv),
                        glossAt(vUv), lightAttenuation(distance)),
                  1.0);
}
