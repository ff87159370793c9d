#version 450 core
// Technique 'ground-truth': about one vertex per texel.
#define MESO_TESS_PER_TEXEL
#include "displace/lib/tess_control.glsl"
