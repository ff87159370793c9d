#include <meso/mesh/curvature.h>

#include <glm/gtx/norm.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace meso {

namespace {

struct PositionHash {
    size_t operator()(const glm::vec3& p) const {
        uint32_t bits[3];
        static_assert(sizeof(bits) == sizeof(glm::vec3));
        std::memcpy(bits, &p, sizeof(bits));
        return size_t(bits[0]) * 73856093u ^ size_t(bits[1]) * 19349663u ^
               size_t(bits[2]) * 83492791u;
    }
};

// Per vertex, the index of the first vertex at the same position (its weld class).
std::vector<uint32_t> weldClasses(const Mesh& mesh) {
    std::unordered_map<glm::vec3, uint32_t, PositionHash> first;
    first.reserve(mesh.positions.size());
    std::vector<uint32_t> cls(mesh.positions.size());
    for (size_t v = 0; v < mesh.positions.size(); ++v)
        cls[v] = first.emplace(mesh.positions[v], uint32_t(v)).first->second;
    return cls;
}

std::vector<glm::vec3> weldedNormals(const Mesh& mesh, const std::vector<uint32_t>& cls) {
    std::vector<glm::vec3> sum(mesh.positions.size(), glm::vec3(0.0f));
    for (size_t c = 0; c + 2 < mesh.indices.size(); c += 3) {
        const uint32_t* i = &mesh.indices[c];
        const glm::vec3 n = glm::cross(mesh.positions[i[1]] - mesh.positions[i[0]],
                                       mesh.positions[i[2]] - mesh.positions[i[0]]);
        for (int k = 0; k < 3; ++k) sum[cls[i[k]]] += n; // |n| = twice the area: area weights
    }
    std::vector<glm::vec3> normals(mesh.positions.size());
    for (size_t v = 0; v < normals.size(); ++v) {
        const glm::vec3 n = sum[cls[v]];
        const float length = glm::length(n);
        normals[v] = length > 0 ? n / length : glm::vec3(0.0f);
    }
    return normals;
}

} // namespace

std::vector<glm::vec3> positionWeldedNormals(const Mesh& mesh) {
    return weldedNormals(mesh, weldClasses(mesh));
}

std::vector<float> vertexMeanCurvature(const Mesh& mesh) {
    const std::vector<uint32_t> cls = weldClasses(mesh);
    const std::vector<glm::vec3> normals = weldedNormals(mesh, cls);
    std::vector<double> weighted(mesh.positions.size(), 0.0), area(mesh.positions.size(), 0.0);
    for (size_t c = 0; c + 2 < mesh.indices.size(); c += 3) {
        const uint32_t* i = &mesh.indices[c];
        const glm::vec3 e1 = mesh.positions[i[1]] - mesh.positions[i[0]];
        const glm::vec3 e2 = mesh.positions[i[2]] - mesh.positions[i[0]];
        const glm::vec3 cross = glm::cross(e1, e2);
        const float twiceArea = glm::length(cross);
        // Slivers (area under 10⁻⁶ of the longest edge squared, such as the near-duplicate pole
        // vertices of a UV sphere) hold no shape but would divide by almost zero.
        const float longest2 =
            std::max({glm::dot(e1, e1), glm::dot(e2, e2),
                      glm::distance2(mesh.positions[i[1]], mesh.positions[i[2]])});
        if (!(twiceArea > 1e-6f * longest2)) continue;
        // The triangle's plane: u along e1, v in the plane at a right angle to it.
        const glm::vec3 u = glm::normalize(e1), v = glm::cross(cross / twiceArea, u);
        const float e1u = glm::dot(e1, u), e2u = glm::dot(e2, u), e2v = glm::dot(e2, v);
        const glm::vec3 dn1 = normals[i[1]] - normals[i[0]];
        const glm::vec3 dn2 = normals[i[2]] - normals[i[0]];
        // S·[e1 e2] = [dn1 dn2] in (u, v) coordinates, e1 = (e1u, 0), e2 = (e2u, e2v):
        // tr(S) = S_uu + S_vv with the inverse of [[e1u, e2u], [0, e2v]].
        const float det = e1u * e2v;
        const float suu = glm::dot(dn1, u) * e2v / det;
        const float svv = (-glm::dot(dn1, v) * e2u + glm::dot(dn2, v) * e1u) / det;
        const double h = 0.5 * double(suu + svv);
        if (!std::isfinite(h)) continue;
        for (int k = 0; k < 3; ++k) {
            weighted[cls[i[k]]] += h * double(twiceArea);
            area[cls[i[k]]] += double(twiceArea);
        }
    }
    std::vector<float> curvature(mesh.positions.size(), 0.0f);
    for (size_t vtx = 0; vtx < curvature.size(); ++vtx)
        if (area[cls[vtx]] > 0) curvature[vtx] = float(weighted[cls[vtx]] / area[cls[vtx]]);
    return curvature;
}

} // namespace meso
