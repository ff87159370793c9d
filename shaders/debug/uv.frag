#version 450 core
// debug-uv: fract(u) in red, fract(v) in green, and in blue a checker of
// the parameter "checker-cells", cells per UV unit. File values exact, as in
// debug-normals.
#include "lib/common.glsl"

in vec3 vPositionWorld;
in vec3 vNormalWorld;
in vec3 vTangentWorld;
in float vSign;
in vec2 vUv;
layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

void main() {
    const vec2 cells = floor(vUv * techniqueParameter(MESO_PARAM_CHECKER_CELLS));
    const vec3 value = vec3(fract(vUv), mod(cells.x + cells.y, 2.0));
    oColor = vec4(srgbToLinear(value), 1.0);
}
