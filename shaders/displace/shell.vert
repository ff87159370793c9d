#version 450 core
// Technique 'shell' (shell maps, Porumbescu et al. 2005; prisms marched per pixel, Wang et al.,
// "Generalized Displacement Maps", EGSR 2004, and Hirche et al. 2004): the vertex stage emits
// each vertex twice, on the base mesh (height 0) and extruded along its normal by the height
// scale (height 1); the geometry stage builds the prisms.
#include "displace/lib/params.glsl"
#include "lib/attributes.glsl"

out vec3 vBase;
out vec3 vTop;
out vec3 vNormal;
out vec2 vUv;

void main() {
    vec3 n = normalize(aNormal);
    vBase = aPosition;
    vTop = aPosition + n * heightScale();
    vNormal = n;
    vUv = aUv;
    gl_Position = modelViewProjection() * vec4(aPosition, 1.0);
}
