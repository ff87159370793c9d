#version 450
// Technique 'tessellation': real vertices displaced on the GPU. The vertex stage passes the
// base mesh through in object space; the control stage sizes each edge from its screen length.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in vec4 aTangent;

layout(location = 0) out vec3 vPosition;
layout(location = 1) out vec3 vNormal;
layout(location = 2) out vec2 vUv;
layout(location = 3) out vec4 vTangent;

void main() {
    vPosition = aPosition;
    vNormal = aNormal;
    vUv = aUv;
    vTangent = aTangent;
}
