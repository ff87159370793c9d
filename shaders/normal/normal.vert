#version 450 core
// normal, vertex stage: world-space surface frame for the fragment stage.
#include "lib/surface.vert.glsl"
