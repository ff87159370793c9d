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

} // namespace meso
