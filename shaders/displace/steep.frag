#version 450 core
// Technique 'steep': see displace/lib/march.glsl and docs/ALGORITHMS.md.
#define MESO_METHOD 2
#include "displace/lib/per_pixel_main.glsl"
