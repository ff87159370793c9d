#version 450 core
// Techniques 'tessellation' and 'ground-truth': real vertices displaced on the GPU. The vertex
// stage passes the base mesh through in object space.
#include "lib/common.glsl"
#include "lib/attributes.glsl"

out vec3 vPosition;
out vec3 vNormal;
out vec2 vUv;
out vec4 vTangent;

void main() {
    vPosition = aPosition;
    vNormal = aNormal;
    vUv = aUv;
    vTangent = aTangent;
}
