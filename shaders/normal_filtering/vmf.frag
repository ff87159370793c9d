#version 450 core
// normal-filtering technique 'vmf', fragment stage: four von Mises-Fisher lobes per texel and
// level (Han et al. 2007; src/meso/filter/normal_mips.h), shaded texel by texel. A mixture is
// not linear in its parameters, and the lobes of neighbouring texels stand for different facets,
// so filtering the parameters (trilinear mean and concentration) would merge them into one wide
// lobe. What is linear is the distribution of normals: the footprint's is the weighted sum of
// the texels' distributions, so each texel a trilinear probe reads (2 x 2 on each of two levels,
// normal_filtering/footprint.glsl) is shaded with its own lobes and the shaded values are blended
// with the filter's weights. Level 0 is different: each texel is one normal (one lobe, r = 1), a
// sample of a continuous normal field, so there the bilinear blend of the mean vectors is the
// field's normal at the probe, shaded once as one lobe. Its shortening 1 - r measures the spread
// of normals over about one texel; a probe of p < 1 texels sees a spread (variance) smaller by
// p^2 on a smooth field, so 1 - r is scaled by min(1, p^2): conventional normal mapping when
// the map is magnified, Toksvig's widening at one texel.
// L and V come in tangent space from normal_tangent_light/normal_tangent_light.vert.
#include "lib/maps.glsl"
#include "normal_filtering/filtered_lobes.glsl"

in vec3 vLightTangent;
in vec3 vViewTangent;
in vec2 vUv;
layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

// Lobe j of texel `texel` at `level`: RGB = 0.5 + 0.5 r mu, A = weight.
vec4 lobeAt(int j, ivec2 texel, int level) {
    if (j == 0) return texelFetch(uFiltered0, texel, level);
    if (j == 1) return texelFetch(uFiltered1, texel, level);
    if (j == 2) return texelFetch(uFiltered2, texel, level);
    return texelFetch(uFiltered3, texel, level);
}

void main() {
    const Footprint f = footprintOf(vUv, dFdx(vUv), dFdy(vUv), vec2(textureSize(uFiltered0, 0)),
                                    techniqueParameter(MESO_PARAM_LOD_BIAS));
    const float distance = length(vLightTangent);
    const vec3 l = vLightTangent / distance, v = normalize(vViewTangent), h = normalize(l + v);
    const float s = materialExponent(glossAt(vUv));
    int levels[2];
    float levelWeights[2];
    trilinearLevels(uFiltered0, f.lod, levels[0], levels[1], levelWeights[0]);
    levelWeights[1] = 1.0 - levelWeights[0];
    float diffuse = 0.0, lobe = 0.0;
    for (int i = 0; i < f.probes; ++i)
        for (int k = 0; k < 2; ++k) {
            if (levelWeights[k] <= 0.0) continue;
            if (levels[k] == 0) {
                const vec3 meanVector = textureLod(uFiltered0, probeUv(f, i), 0.0).xyz * 2.0 - 1.0;
                const float r = max(length(meanVector), 1e-6);
                const float spread = (1.0 - r) * min(1.0, exp2(2.0 * f.lod));
                diffuse += levelWeights[k] * dot(meanVector, l);
                lobe += levelWeights[k] * vmfLobe(meanVector / r, vmfConcentration(1.0 - spread), h, s);
                continue;
            }
            ivec2 texels[4];
            vec4 weights;
            bilinearTexels(uFiltered0, levels[k], probeUv(f, i), texels, weights);
            for (int t = 0; t < 4; ++t) {
                const float w = weights[t] * levelWeights[k];
                if (w <= 0.0) continue;
                for (int j = 0; j < 4; ++j) {
                    const vec4 q = lobeAt(j, texels[t], levels[k]);
                    if (q.w <= 0.0) continue;
                    const vec3 meanVector = q.xyz * 2.0 - 1.0;
                    const float r = length(meanVector);
                    diffuse += w * q.w * dot(meanVector, l);
                    lobe += w * q.w * vmfLobe(meanVector / max(r, 1e-6), vmfConcentration(r), h, s);
                }
            }
        }
    const float n = float(f.probes);
    oColor = vec4(shadeFiltered(diffuse / n, lobe / n, l, albedoAt(vUv), lightAttenuation(distance)),
                  1.0);
}
