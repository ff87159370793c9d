#version 450 core
// Technique 'pom': see displace/lib/march.glsl and docs/ALGORITHMS.md.
#define MESO_METHOD 3
#include "displace/lib/per_pixel_main.glsl"
