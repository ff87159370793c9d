#version 450 core
// debug-tangents: the unit world-space tangent as t/2 + 1/2; where the handedness w is
// negative (mirrored UVs) the colour is inverted, so mirror seams show. File values exact, as
// in debug-normals.
#include "lib/common.glsl"

in vec3 vPositionWorld;
in vec3 vNormalWorld;
in vec3 vTangentWorld;
in float vSign;
in vec2 vUv;
layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

void main() {
    vec3 value = normalize(vTangentWorld) * 0.5 + 0.5;
    if (vSign < 0.0) value = 1.0 - value;
    oColor = vec4(srgbToLinear(clamp(value, 0.0, 1.0)), 1.0);
}
