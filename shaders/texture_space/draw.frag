#version 450 core
// texture-space, drawing pass, fragment stage: the lit texture (mip-mapped after the lighting
// pass) at MESO_TEXTURE_LIT, sampled over the pixel's footprint as the normal-filtering
// techniques sample their chains (normal_filtering/footprint.glsl, 16x anisotropic trilinear):
// lighting first, filtering after, as supersampling does.
#include "lib/common.glsl"
#include "normal_filtering/footprint.glsl"

layout(binding = MESO_TEXTURE_LIT) uniform sampler2D uLitTexture;

in vec2 vUv;
layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

void main() {
    const Footprint f = footprintOf(vUv, dFdx(vUv), dFdy(vUv), vec2(textureSize(uLitTexture, 0)),
                                    techniqueParameter(MESO_PARAM_LOD_BIAS));
    oColor = vec4(sampleFootprint(uLitTexture, f).rgb, 1.0);
}
