// Shared by every meso shader. The preamble before this file (src/meso/render/bindings.h,
// glslPreamble) defines MESO_* binding points; lib/blocks.glsl declares the uniform blocks.
//
// Conventions:
// - UVs are v-up (the mesh convention) and textures are uploaded with their rows flipped, so
//   uv (0, 0) samples the image's bottom-left texel: texel (x, y) of an image whose row 0 is the
//   top has its centre at uv ((x + 0.5) / W, 1 - (y + 0.5) / H).
// - Colours are linear RGB; albedo maps were decoded from sRGB on load; normal maps are linear
//   data, n = 2c - 1, +Y green (OpenGL convention), tangent space per MikkTSpace.
// - Techniques write linear colour; sRGB encoding happens when the image is written or shown.
#include "lib/blocks.glsl"

// Inverse of the sRGB curve: a debug view that wants the file to hold value c writes
// srgbToLinear(c), since the output is encoded to sRGB afterwards.
vec3 srgbToLinear(vec3 c) {
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

vec3 linearToSrgb(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
}
