#version 450
// Technique 'ground-truth': the dense displaced mesh of ground_truth_mesh.h, one vertex per
// texel. Its normals and tangents are the base surface's (the height-map normal is applied in
// the fragment stage, exactly as the per-pixel methods do).
#include "displace/lib/params.glsl"

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in vec4 aTangent;

layout(location = 0) out vec3 vNormalObject;
layout(location = 1) out vec2 vUv;
layout(location = 2) out vec4 vTangent;

void main() {
    vNormalObject = aNormal;
    vUv = aUv;
    vTangent = aTangent;
    gl_Position = uModelViewProjection * vec4(aPosition, 1.0);
}
