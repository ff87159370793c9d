#include <meso/displace/height_field.h>

#include <algorithm>
#include <cmath>

namespace meso {
namespace {

int wrapIndex(int i, int size, HeightWrap wrap) {
    if (wrap == HeightWrap::kClamp) return std::clamp(i, 0, size - 1);
    int r = i % size;
    return r < 0 ? r + size : r;
}

} // namespace

float HeightField::texel(int i, int j) const {
    return heights->at(wrapIndex(i, width(), wrap), wrapIndex(j, height(), wrap), 0);
}

float HeightField::sample(glm::vec2 p) const {
    float cx = p.x - 0.5f, cy = p.y - 0.5f;
    float fx0 = std::floor(cx), fy0 = std::floor(cy);
    int i = int(fx0), j = int(fy0);
    float fx = cx - fx0, fy = cy - fy0;
    float h00 = texel(i, j), h10 = texel(i + 1, j);
    float h01 = texel(i, j + 1), h11 = texel(i + 1, j + 1);
    return (h00 * (1 - fx) + h10 * fx) * (1 - fy) + (h01 * (1 - fx) + h11 * fx) * fy;
}

LayerRay layerRayFromTangent(glm::vec2 entryTexels, glm::vec3 towardEyeTangent,
                             float heightScaleTexels) {
    glm::vec3 v = glm::normalize(towardEyeTangent);
    float z = std::max(v.z, 1e-3f);
    LayerRay ray;
    ray.entryTexels = entryTexels;
    // The ray travels along -v; texel y runs along -v (tangent +y is +v, rows go down).
    ray.slopeTexelsPerDepth = glm::vec2(-v.x, v.y) / z * heightScaleTexels;
    ray.cosTheta = z;
    return ray;
}

} // namespace meso
