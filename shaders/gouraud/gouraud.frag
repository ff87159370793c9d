#version 450 core
// gouraud, fragment stage: interpolated light times the albedo.
#include "lib/maps.glsl"

in vec3 vDiffuseLight;
in vec3 vSpecularLight;
in vec2 vUv;
layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

void main() { oColor = vec4(albedoAt(vUv) * vDiffuseLight + vSpecularLight, 1.0); }
