#version 450 core
// phong, vertex stage: N, L and V to camera space for the rasterizer to interpolate.
#include "lib/common.glsl"
#include "lib/attributes.glsl"

out vec3 vNormalCamera; // unnormalized after interpolation
out vec3 vLightCamera;  // surface -> light, unnormalized
out vec3 vViewCamera;   // surface -> eye, unnormalized
out vec2 vUv;

void main() {
    const vec4 positionCamera = frame.modelView * vec4(aPosition, 1.0);
    vNormalCamera = mat3(frame.normalModelView) * aNormal;
    vLightCamera = (frame.view * frame.lightWorld).xyz - positionCamera.xyz;
    vViewCamera = -positionCamera.xyz;
    vUv = aUv;
    gl_Position = frame.projection * positionCamera;
}
