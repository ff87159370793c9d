#version 450
// Edge factors from each edge's screen-space length, computed from that edge's two end points
// only (both projected, their pixel distance over uTessPixelsPerEdge), so the two patches that
// share an edge compute the same factor from the same two points, in an order-independent way
// (the distance is symmetric), and the edge's vertices coincide: no cracks. The inner factor is
// the largest edge factor. gl_TessLevelOuter[i] is the edge opposite corner i.
#include "displace/lib/params.glsl"

layout(vertices = 3) out;

layout(location = 0) in vec3 vPosition[];
layout(location = 1) in vec3 vNormal[];
layout(location = 2) in vec2 vUv[];
layout(location = 3) in vec4 vTangent[];

layout(location = 0) out vec3 cPosition[];
layout(location = 1) out vec3 cNormal[];
layout(location = 2) out vec2 cUv[];
layout(location = 3) out vec4 cTangent[];

vec2 toPixels(vec3 p) {
    vec4 clip = uModelViewProjection * vec4(p, 1.0);
    return (clip.xy / max(clip.w, 1e-6) * 0.5 + 0.5) * uViewport.xy;
}

float edgeFactor(vec3 a, vec3 b) {
    float pixels = distance(toPixels(a), toPixels(b));
    return clamp(pixels / max(uTessPixelsPerEdge, 0.5), 1.0, 64.0);
}

void main() {
    cPosition[gl_InvocationID] = vPosition[gl_InvocationID];
    cNormal[gl_InvocationID] = vNormal[gl_InvocationID];
    cUv[gl_InvocationID] = vUv[gl_InvocationID];
    cTangent[gl_InvocationID] = vTangent[gl_InvocationID];
    if (gl_InvocationID == 0) {
        float e0 = edgeFactor(vPosition[1], vPosition[2]);
        float e1 = edgeFactor(vPosition[2], vPosition[0]);
        float e2 = edgeFactor(vPosition[0], vPosition[1]);
        gl_TessLevelOuter[0] = e0;
        gl_TessLevelOuter[1] = e1;
        gl_TessLevelOuter[2] = e2;
        gl_TessLevelInner[0] = max(e0, max(e1, e2));
    }
}
