#include <meso/bake/cage.h>

#include <map>
#include <tuple>

namespace meso {

std::vector<glm::vec3> positionAveragedCornerNormals(const Mesh& mesh) {
    // Key by the exact bits of the position: welded only where the file says "same point".
    auto key = [](const glm::vec3& p) { return std::make_tuple(p.x, p.y, p.z); };
    std::map<std::tuple<float, float, float>, uint32_t> slots;
    std::vector<uint32_t> slotOfVertex(mesh.vertexCount());
    for (size_t v = 0; v < mesh.vertexCount(); ++v)
        slotOfVertex[v] =
            slots.emplace(key(mesh.positions[v]), uint32_t(slots.size())).first->second;
    std::vector<glm::dvec3> sums(slots.size(), glm::dvec3(0.0));
    std::vector<glm::vec3> firstFace(slots.size(), glm::vec3(0.0f));
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const uint32_t* i = &mesh.indices[3 * t];
        const glm::vec3 n = glm::cross(mesh.positions[i[1]] - mesh.positions[i[0]],
                                       mesh.positions[i[2]] - mesh.positions[i[0]]);
        for (int c = 0; c < 3; ++c) {
            const uint32_t s = slotOfVertex[i[c]];
            sums[s] += glm::dvec3(n);
            if (firstFace[s] == glm::vec3(0.0f)) firstFace[s] = n;
        }
    }
    std::vector<glm::vec3> normals(mesh.indices.size());
    for (size_t c = 0; c < mesh.indices.size(); ++c) {
        const uint32_t s = slotOfVertex[mesh.indices[c]];
        const double length = glm::length(sums[s]);
        if (length > 0)
            normals[c] = glm::vec3(sums[s] / length);
        else if (firstFace[s] != glm::vec3(0.0f))
            normals[c] = glm::normalize(firstFace[s]);
        else
            normals[c] = mesh.hasNormals() ? mesh.normals[mesh.indices[c]] : glm::vec3(0, 0, 1);
    }
    return normals;
}

CageCorners extrudedCage(const Mesh& low, float extrudeMeshUnits) {
    CageCorners cage;
    cage.smoothNormals = positionAveragedCornerNormals(low);
    cage.positions.resize(low.indices.size());
    for (size_t c = 0; c < low.indices.size(); ++c)
        cage.positions[c] =
            low.positions[low.indices[c]] + extrudeMeshUnits * cage.smoothNormals[c];
    return cage;
}

Result<CageCorners> explicitCage(const Mesh& lowAsRead, const Mesh& cage,
                                 const std::string& cagePath) {
    if (cage.triangleCount() != lowAsRead.triangleCount())
        return inputError(cagePath, "the cage's topology differs from the low mesh: " +
                                        std::to_string(cage.triangleCount()) +
                                        " triangles, the low mesh has " +
                                        std::to_string(lowAsRead.triangleCount()));
    if (cage.vertexCount() != lowAsRead.vertexCount())
        return inputError(
            cagePath,
            "the cage's topology differs from the low mesh: " + std::to_string(cage.vertexCount()) +
                " vertices, the low mesh has " + std::to_string(lowAsRead.vertexCount()));
    for (size_t c = 0; c < cage.indices.size(); ++c)
        if (cage.indices[c] != lowAsRead.indices[c])
            return inputError(cagePath, "the cage's topology differs from the low mesh",
                              "triangle " + std::to_string(c / 3));
    CageCorners corners;
    corners.smoothNormals = positionAveragedCornerNormals(lowAsRead);
    corners.positions.resize(cage.indices.size());
    for (size_t c = 0; c < cage.indices.size(); ++c)
        corners.positions[c] = cage.positions[cage.indices[c]];
    return corners;
}

} // namespace meso
