#version 450 core
// The debug views' vertex stage: world-space surface frame.
#include "lib/surface.vert.glsl"
