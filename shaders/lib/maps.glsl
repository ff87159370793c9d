// The four maps at the texture units of src/meso/render/bindings.h. A map the scene lacks (or
// the viewer switched off) is a 1x1 default: white albedo and gloss, flat normal, height 0.
#include "lib/common.glsl"

layout(binding = MESO_TEXTURE_ALBEDO) uniform sampler2D uAlbedoMap;
layout(binding = MESO_TEXTURE_NORMAL) uniform sampler2D uNormalMap;
layout(binding = MESO_TEXTURE_HEIGHT) uniform sampler2D uHeightMap;
layout(binding = MESO_TEXTURE_GLOSS) uniform sampler2D uGlossMap;

// Where map `slot` (MESO_TEXTURE_*) holds uv: textures meso flips on upload keep v, ASTC blocks
// uploaded as the file holds them (rows top first: material.mapTopRowFirst) take 1 - v. The
// height map is never uploaded that way (its marchers address texels directly).
vec2 mapUv(int slot, vec2 uv) {
    return material.mapTopRowFirst[slot] != 0 ? vec2(uv.x, 1.0 - uv.y) : uv;
}

vec3 albedoAt(vec2 uv) {
    return material.albedo.rgb * texture(uAlbedoMap, mapUv(MESO_TEXTURE_ALBEDO, uv)).rgb;
}

float glossAt(vec2 uv) { return texture(uGlossMap, mapUv(MESO_TEXTURE_GLOSS, uv)).r; }

// The gloss texel at an explicit level (vertex stages, which have no derivatives).
float glossLodAt(vec2 uv, float lod) {
    return textureLod(uGlossMap, mapUv(MESO_TEXTURE_GLOSS, uv), lod).r;
}

// A normal-map texel decoded: n = 2c - 1 (+Y green), normalized. Two-channel maps (BC5, rg
// encodings) read blue 0, a z of -1 no tangent-space map holds: their z is rebuilt from x and y,
// z = sqrt(1 - x^2 - y^2), as meso's rg decode does.
vec3 tangentNormalFromTexel(vec3 c) {
    vec3 n = c * 2.0 - 1.0;
    if (c.z == 0.0) n.z = sqrt(max(0.0, 1.0 - dot(n.xy, n.xy)));
    return normalize(n);
}

// The unit tangent-space normal at uv.
vec3 normalTangentAt(vec2 uv) {
    return tangentNormalFromTexel(texture(uNormalMap, mapUv(MESO_TEXTURE_NORMAL, uv)).xyz);
}

// The same at an explicit level (loops, where derivatives are undefined).
vec3 normalTangentLodAt(vec2 uv, float lod) {
    return tangentNormalFromTexel(textureLod(uNormalMap, mapUv(MESO_TEXTURE_NORMAL, uv), lod).xyz);
}

// (dh/du, dh/dv) of the height map in height units per UV unit: central differences one texel
// apart on the base level (bilinear, so the derivative is continuous between texel centres).
vec2 heightGradientAt(vec2 uv) {
    const vec2 size = vec2(textureSize(uHeightMap, 0));
    const vec2 du = vec2(1.0 / size.x, 0.0);
    const vec2 dv = vec2(0.0, 1.0 / size.y);
    const float hu = textureLod(uHeightMap, uv + du, 0.0).r - textureLod(uHeightMap, uv - du, 0.0).r;
    const float hv = textureLod(uHeightMap, uv + dv, 0.0).r - textureLod(uHeightMap, uv - dv, 0.0).r;
    return vec2(hu * size.x, hv * size.y) * 0.5;
}
