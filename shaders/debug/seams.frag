#version 450 core
// debug-seams, line pass: a constant colour, the seam-red, -green and -blue parameters.
#include "lib/common.glsl"

layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

void main() {
    oColor = vec4(techniqueParameter(MESO_PARAM_SEAM_RED), techniqueParameter(MESO_PARAM_SEAM_GREEN),
                  techniqueParameter(MESO_PARAM_SEAM_BLUE), 1.0);
}
