#version 450 core
// bump (Blinn 1978): the height map's derivatives perturb the normal with the tangent frame,
//   N' = N + B_s T + B_t B,  B_s = -k dh/du,  B_t = -k dh/dv,
// k = material.heightScale (mesh units per height unit). T and B are the unit tangent and
// bitangent (B = w cross(N, T)); for a surface whose tangents span one mesh unit per UV unit
// N' is exactly the normal of the displaced surface p + k h N (to first order in k h).
#include "lib/lighting.glsl"
#include "lib/maps.glsl"

in vec3 vPositionWorld;
in vec3 vNormalWorld;
in vec3 vTangentWorld;
in float vSign;
in vec2 vUv;
layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

void main() {
    const vec3 n = normalize(vNormalWorld);
    const vec3 t = normalize(vTangentWorld - n * dot(n, vTangentWorld));
    const vec3 b = vSign * cross(n, t);
    const vec2 gradient = heightGradientAt(vUv) * material.heightScale;
    const vec3 bumped = normalize(n - gradient.x * t - gradient.y * b);
    const vec3 toLight = frame.lightWorld.xyz - vPositionWorld;
    const float distance = length(toLight);
    const vec3 v = normalize(frame.cameraWorld.xyz - vPositionWorld);
    oColor = vec4(shade(bumped, toLight / distance, v, albedoAt(vUv), glossAt(vUv),
                        lightAttenuation(distance)),
                  1.0);
}
