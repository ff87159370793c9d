#include <meso_support/render/cpu_shading.h>

#include <algorithm>
#include <cmath>

namespace meso::render {

glm::vec3 shadeCpu(const glm::vec3& n, const glm::vec3& l, const glm::vec3& v,
                   const glm::vec3& albedo, float gloss, float distance, const FrameBlock& frame,
                   const MaterialBlock& material) {
    const glm::vec3 k = glm::vec3(frame.lightAttenuation);
    const float attenuation = 1.0f / (k.x + k.y * distance + k.z * distance * distance);
    const float nl = glm::dot(n, l);
    float lobe = 0.0f;
    if (nl > 0.0f) {
        const float exponent = std::max(material.shininess * gloss, 1.0f);
        const float base = material.specularModel == kSpecularPhong
                               ? glm::dot(glm::reflect(-l, n), v)
                               : glm::dot(n, glm::normalize(l + v));
        lobe = std::pow(std::max(base, 0.0f), exponent);
    }
    return albedo * material.ambient +
           glm::vec3(frame.lightColor) * attenuation *
               (albedo * std::max(nl, 0.0f) + glm::vec3(material.specular) * lobe);
}

} // namespace meso::render
