#version 450 core
// One prism per triangle: the top cap (the extruded triangle) and three side quads; the base
// cap is the mesh itself, which no eye outside the object sees first. Every vertex carries its
// layer coordinate (texel.xy, depth: 0 on the cap, 1 on the base) and the prism's flat frame,
// the inverse of (dP/du, dP/dv, -N · scale) of the base triangle, which maps the object-space
// view direction into (uv, depth) per unit length (the unnormalized frame, as the per-pixel
// methods use). The sides are drawn double-sided: the fragment stage keeps only the face
// where a ray enters and discards rays that leave the prism.
#include "displace/lib/params.glsl"
#include "displace/lib/layer.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 15) out;

in vec3 vBase[];
in vec3 vTop[];
in vec3 vNormal[];
in vec2 vUv[];

out vec3 gPositionObject;
out vec3 gLayer; // texel.xy, depth
flat out mat3 gObjectToLayer;
flat out vec2 gUv0;
flat out vec2 gUv1;
flat out vec2 gUv2;
flat out vec3 gFaceNormal;

void emitCorner(vec3 p, vec2 uv, float depth, mat3 toLayer) {
    gPositionObject = p;
    gLayer = vec3(uvToTexel(uv), depth);
    gObjectToLayer = toLayer;
    gUv0 = vUv[0];
    gUv1 = vUv[1];
    gUv2 = vUv[2];
    gl_Position = modelViewProjection() * vec4(p, 1.0);
    EmitVertex();
}

void main() {
    vec3 e1 = vBase[1] - vBase[0], e2 = vBase[2] - vBase[0];
    vec2 t1 = vUv[1] - vUv[0], t2 = vUv[2] - vUv[0];
    float det = t1.x * t2.y - t1.y * t2.x;
    if (abs(det) < 1e-20) return; // no uv area: nothing to march
    vec3 dPdu = (e1 * t2.y - e2 * t1.y) / det;
    vec3 dPdv = (e2 * t1.x - e1 * t2.x) / det;
    vec3 n = normalize(cross(e1, e2));
    gFaceNormal = n;
    mat3 toLayer = inverse(mat3(dPdu, dPdv, -n * heightScale()));

    emitCorner(vTop[0], vUv[0], 0.0, toLayer);
    emitCorner(vTop[1], vUv[1], 0.0, toLayer);
    emitCorner(vTop[2], vUv[2], 0.0, toLayer);
    EndPrimitive();
    for (int i = 0; i < 3; ++i) {
        int j = (i + 1) % 3;
        emitCorner(vBase[i], vUv[i], 1.0, toLayer);
        emitCorner(vBase[j], vUv[j], 1.0, toLayer);
        emitCorner(vTop[i], vUv[i], 0.0, toLayer);
        emitCorner(vTop[j], vUv[j], 0.0, toLayer);
        EndPrimitive();
    }
}
