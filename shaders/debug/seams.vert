#version 450 core
// debug-seams, line pass: the seam edges, pulled a little towards the eye so they win the
// depth test against their own triangles.
#include "lib/common.glsl"
#include "lib/attributes.glsl"

void main() {
    vec4 clip = frame.projection * frame.modelView * vec4(aPosition, 1.0);
    clip.z -= 1e-3 * clip.w;
    gl_Position = clip;
}
