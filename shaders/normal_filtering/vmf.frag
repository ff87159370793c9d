#version 450 core
// normal-filtering technique 'vmf', fragment stage: up to four von Mises-Fisher lobes per texel
// and level (Han et al. 2007; src/meso/filter/normal_mips.h), shaded texel by texel. A mixture is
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
// The lobes come two per RGBA32UI texel (src/meso/render/vmf_lobe_pairs.h: octahedral μ,
// half-float 1 - r and weight), sorted by weight with near-parallel lobes merged, so one fetch
// reads two lobes and the second pair is read only where lobe 1 is not empty. Level 0 also sits
// in uFiltered0 as floats, for the hardware's bilinear filter.
// L and V come in tangent space from normal_tangent_light/normal_tangent_light.vert.
#include "lib/maps.glsl"
#include "normal_filtering/filtered_lobes.glsl"

layout(binding = MESO_TEXTURE_FILTERED_1) uniform usampler2D uLobes01; // lobes 0 and 1
layout(binding = MESO_TEXTURE_FILTERED_2) uniform usampler2D uLobes23; // lobes 2 and 3

in vec3 vLightTangent;
in vec3 vViewTangent;
in vec2 vUv;
layout(location = MESO_OUTPUT_COLOR) out vec4 oColor;

// The unit vector of an octahedral square point (maps/octahedral.h's octUnproject).
vec3 octUnproject(vec2 p) {
    vec3 n = vec3(p, 1.0 - abs(p.x) - abs(p.y));
    if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * vec2(p.x >= 0.0 ? 1.0 : -1.0, p.y >= 0.0 ? 1.0 : -1.0);
    return normalize(n);
}

struct Shading {
    float diffuse; // sum of w α r μ.l
    float lobe;    // sum of w α vmfLobe
};

// Adds the lobe packed in (direction, spreadWeight) with filter weight w; returns its α.
float addLobe(uint direction, uint spreadWeight, float w, vec3 l, vec3 h, float s,
              inout Shading shading) {
    const vec2 spreadAndWeight = unpackHalf2x16(spreadWeight);
    const float weight = w * spreadAndWeight.y;
    if (weight > 0.0) {
        const vec3 mu = octUnproject(unpackUnorm2x16(direction) * 2.0 - 1.0);
        const float r = 1.0 - spreadAndWeight.x;
        shading.diffuse += weight * r * dot(mu, l);
        shading.lobe += weight * vmfLobe(mu, vmfConcentrationOfSpread(spreadAndWeight.x), h, s);
    }
    return spreadAndWeight.y;
}

// The lobes of the 2 x 2 texels a bilinear probe of `level` (>= 1) reads at uv, with the
// level's trilinear weight.
void addLevel(int level, float levelWeight, vec2 uv, vec3 l, vec3 h, float s,
              inout Shading shading) {
    ivec2 texels[4];
    vec4 weights;
    bilinearTexels(textureSize(uLobes01, 0), level, uv, texels, weights);
    for (int t = 0; t < 4; ++t) {
        const float w = weights[t] * levelWeight;
        if (w <= 0.0) continue;
        const uvec4 first = texelFetch(uLobes01, texels[t], level);
        addLobe(first.x, first.y, w, l, h, s, shading);
        if (addLobe(first.z, first.w, w, l, h, s, shading) > 0.0) {
            const uvec4 second = texelFetch(uLobes23, texels[t], level);
            addLobe(second.x, second.y, w, l, h, s, shading);
            addLobe(second.z, second.w, w, l, h, s, shading);
        }
    }
}

void main() {
    const Footprint f = footprintOf(vUv, dFdx(vUv), dFdy(vUv), vec2(textureSize(uFiltered0, 0)),
                                    techniqueParameter(MESO_PARAM_LOD_BIAS));
    const float distance = length(vLightTangent);
    const vec3 l = vLightTangent / distance, v = normalize(vViewTangent), h = normalize(l + v);
    const float s = materialExponent(glossAt(vUv));
    int fine, coarse;
    float fineWeight;
    trilinearLevels(textureQueryLevels(uLobes01), f.lod, fine, coarse, fineWeight);
    const float coarseWeight = 1.0 - fineWeight;
    Shading shading = Shading(0.0, 0.0);
    for (int i = 0; i < f.probes; ++i) {
        const vec2 uv = probeUv(f, i);
        if (fine == 0) {
            const vec3 meanVector = textureLod(uFiltered0, uv, 0.0).xyz * 2.0 - 1.0;
            const float r = max(length(meanVector), 1e-6);
            const float spread = (1.0 - r) * min(1.0, exp2(2.0 * f.lod));
            shading.diffuse += fineWeight * dot(meanVector, l);
            shading.lobe += fineWeight * vmfLobe(meanVector / r, vmfConcentrationOfSpread(spread), h, s);
        } else {
            addLevel(fine, fineWeight, uv, l, h, s, shading);
        }
        // The coarser level is never 0; its weight is 0 at the top of the chain.
        if (coarseWeight > 0.0) addLevel(coarse, coarseWeight, uv, l, h, s, shading);
    }
    const float n = float(f.probes);
    oColor = vec4(shadeFiltered(shading.diffuse / n, shading.lobe / n, l, albedoAt(vUv),
                                lightAttenuation(distance)),
                  1.0);
}
