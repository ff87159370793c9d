#version 450 core
// texture-space, lighting pass, vertex stage: the mesh drawn in its UV atlas (the render target
// is the lit texture, one pixel per normal-map texel), carrying the same tangent-space light and
// view vectors as normal_tangent_light/normal_tangent_light.vert, so every texel is lit with its full-resolution normal.
#include "lib/common.glsl"
#include "lib/attributes.glsl"

out vec3 vLightTangent; // surface -> light, tangent space, unnormalized
out vec3 vViewTangent;  // surface -> eye, tangent space, unnormalized
out vec2 vUv;

void main() {
    const vec3 n = normalize(aNormal);
    const vec3 t = normalize(aTangent.xyz - n * dot(n, aTangent.xyz));
    const vec3 b = (aTangent.w < 0.0 ? -1.0 : 1.0) * cross(n, t);
    const mat3 tangentFromObject = transpose(mat3(t, b, n));
    vLightTangent = tangentFromObject * (frame.lightObject.xyz - aPosition);
    vViewTangent = tangentFromObject * (frame.cameraObject.xyz - aPosition);
    vUv = aUv;
    // UV (0, 0) is the bottom-left of the texture, as the maps are uploaded (lib/common.glsl).
    gl_Position = vec4(aUv * 2.0 - 1.0, 0.0, 1.0);
}
