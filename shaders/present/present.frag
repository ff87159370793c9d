#version 450 core
// present, fragment stage: shows the linear frames rendered offscreen in the window, encoded
// to sRGB here (the window's framebuffer is plain 8-bit). Left of uSplit (a share of the
// width) comes from the left texture, right of it from the right one; a 1-pixel line marks
// the split when the two differ.
#include "lib/common.glsl"

layout(binding = MESO_TEXTURE_PRESENT_LEFT) uniform sampler2D uPresentLeft;
layout(binding = MESO_TEXTURE_PRESENT_RIGHT) uniform sampler2D uPresentRight;
uniform float uSplit; // 1: left texture only

in vec2 vScreenUv;
layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

void main() {
    const ivec2 texel = ivec2(gl_FragCoord.xy);
    const float splitX = uSplit * frame.viewport.x;
    vec3 linear = gl_FragCoord.x < splitX ? texelFetch(uPresentLeft, texel, 0).rgb
                                          : texelFetch(uPresentRight, texel, 0).rgb;
    if (uSplit < 1.0 && abs(gl_FragCoord.x - splitX) < 0.5) linear = vec3(1.0);
    oColor = vec4(linearToSrgb(linear), 1.0);
}
