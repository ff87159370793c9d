#version 450 core
// Technique 'relief': see displace/lib/march.glsl and docs/ALGORITHMS.md.
#define MESO_METHOD 4
#include "displace/lib/per_pixel_main.glsl"
