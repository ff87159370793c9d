#version 450 core
// normal, fragment stage: the TBN applied per pixel. The map's normal goes to world space
// through the interpolated, unnormalized MikkTSpace frame (lib/tangent_frame.glsl); lighting
// happens in world space.
#include "lib/lighting.glsl"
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
    const vec3 toLight = frame.lightWorld.xyz - vPositionWorld;
    const float distance = length(toLight);
    const vec3 v = normalize(frame.cameraWorld.xyz - vPositionWorld);
    oColor = vec4(shade(n, toLight / distance, v, albedoAt(vUv), glossAt(vUv),
                        lightAttenuation(distance)),
                  1.0);
}
