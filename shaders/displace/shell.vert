#version 450
// Technique 'shell' (shell maps, Porumbescu et al. 2005; prisms marched per pixel, Wang et al.,
// "Generalized Displacement Maps", EGSR 2004, and Hirche et al. 2004): the vertex stage emits
// each vertex twice, on the base mesh (height 0) and extruded along its normal by the height
// scale (height 1); the geometry stage builds the prisms.
#include "displace/lib/params.glsl"

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;

layout(location = 0) out vec3 vBase;
layout(location = 1) out vec3 vTop;
layout(location = 2) out vec3 vNormal;
layout(location = 3) out vec2 vUv;

void main() {
    vec3 n = normalize(aNormal);
    vBase = aPosition;
    vTop = aPosition + n * uHeightScale;
    vNormal = n;
    vUv = aUv;
    gl_Position = uModelViewProjection * vec4(aPosition, 1.0);
}
