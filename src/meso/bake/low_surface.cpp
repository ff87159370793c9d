#include <meso/bake/low_surface.h>

#include <meso/core/check.h>

#include <algorithm>
#include <cmath>

namespace meso {

LowSurface::LowSurface(const Mesh& low, const CageCorners& cage) {
    MESO_CHECK(low.hasNormals() && low.hasTangents(), "the low mesh needs normals and tangents");
    MESO_CHECK(cage.positions.size() == low.indices.size() &&
                   cage.smoothNormals.size() == low.indices.size(),
               "the cage needs one entry per corner");
    mTriangles.resize(low.triangleCount());
    for (size_t t = 0; t < mTriangles.size(); ++t) {
        LowTriangle& out = mTriangles[t];
        for (int k = 0; k < 3; ++k) {
            const size_t c = 3 * t + size_t(k);
            const uint32_t v = low.indices[c];
            const glm::vec3 n = low.normals[v];
            const glm::vec4 tangent = low.tangents[v];
            out.position[k] = low.positions[v];
            out.cage[k] = cage.positions[c];
            out.smoothNormal[k] = cage.smoothNormals[c];
            out.normal[k] = n;
            out.tangent[k] = glm::vec3(tangent);
            out.bitangent[k] = tangent.w * glm::cross(n, glm::vec3(tangent));
            out.sign[k] = tangent.w;
        }
    }
}

BakeRay sampleRay(const LowSurface& surface, const TexelSample& s, float maxFront, float maxBack,
                  float& front) {
    const LowTriangle& t = surface.triangle(s.triangle);
    const glm::vec3 position = interpolateCorners(t.position, s.barycentric);
    const glm::vec3 toLow = position - interpolateCorners(t.cage, s.barycentric);
    const float cageDistance = std::sqrt(glm::dot(toLow, toLow));
    glm::vec3 direction;
    // cageDistance > 1e-7 · max(1, |position|), squared.
    if (cageDistance * cageDistance > 1e-14f * std::max(1.0f, glm::dot(position, position)))
        direction = toLow * (1.0f / cageDistance);
    else {
        // The cage touches the low surface here: go against the averaged normal.
        const glm::vec3 smooth = interpolateCorners(t.smoothNormal, s.barycentric);
        const float n = glm::length(smooth);
        direction = n > 0 ? -smooth / n : glm::vec3(0, 0, -1);
    }
    front = maxFront >= 0 ? maxFront : cageDistance;
    const float back = maxBack >= 0 ? maxBack : cageDistance;
    BakeRay ray;
    ray.origin = position - front * direction;
    ray.direction = direction;
    ray.tNear = 0;
    ray.tFar = front + back;
    return ray;
}

} // namespace meso
