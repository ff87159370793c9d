#version 450 core
// normal-world, vertex stage: world-space surface frame for the fragment stage.
#include "lib/surface.vert.glsl"
