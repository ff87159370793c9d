#version 450 core
// debug-seams, line pass: a constant colour, technique.values[0].rgb.
#include "lib/common.glsl"

layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

void main() { oColor = vec4(technique.values[0].rgb, 1.0); }
