#version 450
// The base mesh for the per-pixel methods (parallax, steep, pom, relief, maxmip): object-space
// position, normal and uv go to the fragment stage, which builds the unnormalized frame from
// their derivatives.
#include "displace/lib/params.glsl"

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;

layout(location = 0) out vec3 vPositionObject;
layout(location = 1) out vec3 vNormalObject;
layout(location = 2) out vec2 vUv;

void main() {
    vPositionObject = aPosition;
    vNormalObject = aNormal;
    vUv = aUv;
    gl_Position = uModelViewProjection * vec4(aPosition, 1.0);
}
