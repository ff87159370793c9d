// The lighting model every technique shares, in whatever space its vectors live (camera,
// world or tangent space): a point light with attenuation 1 / (c + l d + q d^2), Lambert
// diffuse, and a Blinn-Phong (N.H, Blinn 1977) or Phong (R.V, Phong 1975) specular lobe whose
// exponent is shininess x gloss (clamped to at least 1). The highlight is zero where N.L <= 0.
//   colour = albedo ambient + light att (albedo max(N.L, 0) + specular lobe)
// src/meso_support/render/cpu_shading.h evaluates the same formula on the CPU for the tests.
#include "lib/common.glsl"

float lightAttenuation(float distance) {
    const vec3 k = frame.lightAttenuation.xyz;
    return 1.0 / (k.x + k.y * distance + k.z * distance * distance);
}

// The light's share without albedo: x = diffuse factor max(N.L, 0), y = specular lobe.
vec2 lightingTerms(vec3 n, vec3 l, vec3 v, float gloss) {
    const float nl = dot(n, l);
    float lobe = 0.0;
    if (nl > 0.0) {
        const float exponent = max(material.shininess * gloss, 1.0);
        if (material.specularModel == MESO_SPECULAR_PHONG)
            lobe = pow(max(dot(reflect(-l, n), v), 0.0), exponent);
        else
            lobe = pow(max(dot(n, normalize(l + v)), 0.0), exponent);
    }
    return vec2(max(nl, 0.0), lobe);
}

// n, l, v: unit normal, unit direction to the light, unit direction to the eye.
vec3 shade(vec3 n, vec3 l, vec3 v, vec3 albedo, float gloss, float attenuation) {
    const vec2 terms = lightingTerms(n, l, v, gloss);
    return albedo * material.ambient +
           frame.lightColor.rgb * attenuation * (albedo * terms.x + material.specular.rgb * terms.y);
}
