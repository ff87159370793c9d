#version 450 core
// debug-normals: the shading normal, world space (normal map applied through the MikkTSpace
// frame), shown as n/2 + 1/2. Written pre-decoded from sRGB so the image file holds exactly
// n/2 + 1/2 (the output is sRGB-encoded afterwards).
#include "lib/maps.glsl"
#include "lib/tangent_frame.glsl"

in vec3 vPositionWorld;
in vec3 vNormalWorld;
in vec3 vTangentWorld;
in float vSign;
in vec2 vUv;
layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

void main() {
    const vec3 n = tangentToSurface(normalTangentAt(vUv), vNormalWorld, vTangentWorld, vSign);
    oColor = vec4(srgbToLinear(clamp(n * 0.5 + 0.5, 0.0, 1.0)), 1.0);
}
