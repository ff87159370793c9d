#version 450
// Displaces each generated vertex along the interpolated normal by (h - uBaseHeight) · scale,
// h read at level 0 (textureLod: no derivatives here). `precise` keeps the interpolation of a
// shared edge's points bit-identical in both patches (no fused-multiply reordering). At a UV
// seam the two sides read the height map at different uvs: seamless (periodic) maps, or maps
// baked with matching seam texels, give the same height there.
#include "displace/lib/params.glsl"
#include "displace/lib/layer.glsl"

layout(triangles, fractional_odd_spacing, ccw) in;

layout(location = 0) in vec3 cPosition[];
layout(location = 1) in vec3 cNormal[];
layout(location = 2) in vec2 cUv[];
layout(location = 3) in vec4 cTangent[];

layout(location = 0) out vec3 tNormal;
layout(location = 1) out vec2 tUv;
layout(location = 2) out vec4 tTangent;

void main() {
    precise vec3 p = gl_TessCoord.x * cPosition[0] + gl_TessCoord.y * cPosition[1] +
                     gl_TessCoord.z * cPosition[2];
    vec3 n = normalize(gl_TessCoord.x * cNormal[0] + gl_TessCoord.y * cNormal[1] +
                       gl_TessCoord.z * cNormal[2]);
    precise vec2 uv = gl_TessCoord.x * cUv[0] + gl_TessCoord.y * cUv[1] + gl_TessCoord.z * cUv[2];
    vec4 t = gl_TessCoord.x * cTangent[0] + gl_TessCoord.y * cTangent[1] +
             gl_TessCoord.z * cTangent[2];
    float h = textureLod(uHeightMap, uv, 0.0).r;
    precise vec3 displaced = p + n * ((h - uBaseHeight) * uHeightScale);
    tNormal = n;
    tUv = uv;
    tTangent = vec4(t.xyz, cTangent[0].w);
    gl_Position = uModelViewProjection * vec4(displaced, 1.0);
}
