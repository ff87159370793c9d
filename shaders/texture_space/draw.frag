#version 450 core
// texture-space, drawing pass, fragment stage: the lit texture (mip-mapped after the lighting
// pass) at unit 4 (kLitTextureUnit in src/meso/render/techniques/texture_space.cpp), sampled
// trilinearly: lighting first, filtering after, as supersampling does.
#include "lib/common.glsl"

layout(binding = 4) uniform sampler2D uLitTexture;

in vec2 vUv;
layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

void main() { oColor = vec4(texture(uLitTexture, vUv).rgb, 1.0); }
