#version 450 core
// The base mesh for the per-pixel methods (parallax, steep, pom, relief, maxmip): object-space
// position, normal and uv go to the fragment stage, which builds the unnormalized frame from
// their derivatives.
#include "displace/lib/params.glsl"
#include "lib/attributes.glsl"

out vec3 vPositionObject;
out vec3 vNormalObject;
out vec2 vUv;

void main() {
    vPositionObject = aPosition;
    vNormalObject = aNormal;
    vUv = aUv;
    gl_Position = modelViewProjection() * vec4(aPosition, 1.0);
}
