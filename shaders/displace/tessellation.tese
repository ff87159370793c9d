#version 450 core
// Displaces each generated vertex along the interpolated normal by
// (h - baseHeight()) · height scale, h read at level 0 (textureLod: no derivatives here).
// `precise` keeps a shared edge's points bit-identical in both patches. At a UV seam the two
// sides read the height map at different uvs: seamless (periodic) maps, or maps baked with
// matching seam texels, give the same height there.
#include "displace/lib/params.glsl"
#include "lib/maps.glsl"

layout(triangles, equal_spacing, ccw) in;

in vec3 cPosition[];
in vec3 cNormal[];
in vec2 cUv[];
in vec4 cTangent[];

out vec3 tPositionObject;
out vec3 tBaseObject;
out vec3 tNormal;
out vec2 tUv;
out vec4 tTangent;

void main() {
    vec3 w = gl_TessCoord;
    precise vec3 p = w.x * cPosition[0] + w.y * cPosition[1] + w.z * cPosition[2];
    vec3 n = normalize(w.x * cNormal[0] + w.y * cNormal[1] + w.z * cNormal[2]);
    precise vec2 uv = w.x * cUv[0] + w.y * cUv[1] + w.z * cUv[2];
    vec4 t = w.x * cTangent[0] + w.y * cTangent[1] + w.z * cTangent[2];
    float h = textureLod(uHeightMap, uv, 0.0).r;
    precise vec3 displaced = p + n * ((h - baseHeight()) * heightScale());
    tPositionObject = displaced;
    tBaseObject = p;
    tNormal = n;
    tUv = uv;
    tTangent = vec4(t.xyz, cTangent[0].w);
    gl_Position = modelViewProjection() * vec4(displaced, 1.0);
}
