#version 450 core
// debug-footprint, fragment stage: the pixel's footprint in the normal map, as the
// normal-filtering techniques see it (normal_filtering/footprint.glsl): R = texels of level 0
// per pixel (area of the derivative parallelogram), G = probes along the major axis,
// B = level of detail without bias. Written as exact values; 0 where nothing is drawn.
#include "lib/maps.glsl"
#include "normal_filtering/footprint.glsl"

in vec2 vUv;
layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

void main() {
    const vec2 size = vec2(textureSize(uNormalMap, 0));
    const vec2 dx = dFdx(vUv) * size, dy = dFdy(vUv) * size;
    const Footprint f = footprintOf(vUv, dFdx(vUv), dFdy(vUv), size, 0.0);
    oColor = vec4(abs(dx.x * dy.y - dx.y * dy.x), float(f.probes), f.lod, 1.0);
}
