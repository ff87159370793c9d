#version 450 core
// texture-space, lighting pass, fragment stage: lib/lighting.glsl's model with the map's
// level-0 normal (explicit LOD: the atlas pass has one pixel per texel anyway).
#include "lib/lighting.glsl"
#include "lib/maps.glsl"

in vec3 vLightTangent;
in vec3 vViewTangent;
in vec2 vUv;
layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

void main() {
    const float distance = length(vLightTangent);
    const vec3 normal = normalTangentLodAt(vUv, 0.0);
    oColor = vec4(shade(normal, vLightTangent / distance, normalize(vViewTangent), albedoAt(vUv),
                        glossAt(vUv), lightAttenuation(distance)),
                  1.0);
}
