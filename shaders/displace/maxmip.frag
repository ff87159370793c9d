#version 450 core
// Technique 'maxmip': see displace/lib/march.glsl and docs/ALGORITHMS.md.
#define MESO_METHOD 5
#include "displace/lib/per_pixel_main.glsl"
