#version 450 core
// Technique 'parallax': see displace/lib/march.glsl and docs/ALGORITHMS.md.
#define MESO_METHOD 1
#include "displace/lib/per_pixel_main.glsl"
