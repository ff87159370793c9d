#version 450 core
// bump, vertex stage: world-space surface frame for the fragment stage.
#include "lib/surface.vert.glsl"
