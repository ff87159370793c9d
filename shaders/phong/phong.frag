#version 450 core
// phong, fragment stage: normalize the interpolated vectors and light per pixel.
#include "lib/lighting.glsl"
#include "lib/maps.glsl"

in vec3 vNormalCamera;
in vec3 vLightCamera;
in vec3 vViewCamera;
in vec2 vUv;
layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

void main() {
    const vec3 n = normalize(vNormalCamera);
    const float distance = length(vLightCamera);
    const vec3 l = vLightCamera / distance;
    const vec3 v = normalize(vViewCamera);
    oColor = vec4(shade(n, l, v, albedoAt(vUv), glossAt(vUv), lightAttenuation(distance)), 1.0);
}
