#version 450 core
// Technique 'tessellation': edge factors from screen-space edge lengths.
#include "displace/lib/tess_control.glsl"
