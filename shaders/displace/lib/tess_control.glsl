// The tessellation control stage of 'tessellation' and 'ground-truth'. Each edge's factor comes
// from that edge's two end points only, with a symmetric formula, so the two patches sharing
// an edge compute the same factor and their edge vertices coincide: no cracks. The inner factor
// is the largest edge factor; gl_TessLevelOuter[i] is the edge opposite corner i.
//  - tessellation: the edge's length on screen in pixels / pixelsPerEdge().
//  - ground-truth (MESO_TESS_PER_TEXEL): twice the edge's length in texels, so the displaced
//    mesh has two vertices per texel: where base vertices lie on texel corners, every texel
//    centre is a vertex and the mesh is the bilinear surface the per-pixel methods intersect,
//    exactly along the texel axes. The technique pre-splits the base mesh on the CPU so that no
//    edge needs more than 8 segments (llvmpipe drops primitives of patches past about that;
//    GL allows 64).

#include "displace/lib/params.glsl"
#include "lib/maps.glsl"

layout(vertices = 3) out;

in vec3 vPosition[];
in vec3 vNormal[];
in vec2 vUv[];
in vec4 vTangent[];

out vec3 cPosition[];
out vec3 cNormal[];
out vec2 cUv[];
out vec4 cTangent[];

vec2 toPixels(vec3 p) {
    vec4 clip = modelViewProjection() * vec4(p, 1.0);
    return (clip.xy / max(clip.w, 1e-6) * 0.5 + 0.5) * frame.viewport.xy;
}

float edgeFactor(int a, int b) {
#ifdef MESO_TESS_PER_TEXEL
    float segments = 2.0 * length((vUv[a] - vUv[b]) * vec2(textureSize(uHeightMap, 0)));
#else
    float segments = distance(toPixels(vPosition[a]), toPixels(vPosition[b])) / pixelsPerEdge();
#endif
#ifdef MESO_TESS_PER_TEXEL
    return clamp(segments, 1.0, 8.0);
#else
    return clamp(segments, 1.0, 64.0);
#endif
}

void main() {
    cPosition[gl_InvocationID] = vPosition[gl_InvocationID];
    cNormal[gl_InvocationID] = vNormal[gl_InvocationID];
    cUv[gl_InvocationID] = vUv[gl_InvocationID];
    cTangent[gl_InvocationID] = vTangent[gl_InvocationID];
    if (gl_InvocationID == 0) {
        float e0 = edgeFactor(1, 2), e1 = edgeFactor(2, 0), e2 = edgeFactor(0, 1);
        gl_TessLevelOuter[0] = e0;
        gl_TessLevelOuter[1] = e1;
        gl_TessLevelOuter[2] = e2;
        gl_TessLevelInner[0] = max(e0, max(e1, e2));
    }
}
