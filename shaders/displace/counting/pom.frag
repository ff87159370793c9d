#version 450 core
// The instrumented variant of 'pom' for the benchmark: counts texture fetches in an atomic
// counter (binding MESO_COUNTER_FETCHES).
#define MESO_COUNT_FETCHES
#define MESO_METHOD 3
#include "displace/lib/per_pixel_main.glsl"
