#version 450 core
// normal-tangent-light, fragment stage: the decoded map normal lit against the interpolated tangent-space
// L and V (the frame is orthonormal, so |L| is still the distance to the light).
#include "lib/lighting.glsl"
#include "lib/maps.glsl"

in vec3 vLightTangent;
in vec3 vViewTangent;
in vec2 vUv;
layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

void main() {
    const float distance = length(vLightTangent);
    oColor = vec4(shade(normalTangentAt(vUv), vLightTangent / distance, normalize(vViewTangent),
                        albedoAt(vUv), glossAt(vUv), lightAttenuation(distance)),
                  1.0);
}
