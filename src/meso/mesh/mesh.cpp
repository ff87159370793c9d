#include <meso/mesh/mesh.h>

#include <cmath>

namespace meso {

Bounds computeBounds(const Mesh& mesh) {
    Bounds bounds;
    for (const glm::vec3& p : mesh.positions) {
        bounds.min = glm::min(bounds.min, p);
        bounds.max = glm::max(bounds.max, p);
    }
    return bounds;
}

namespace {

template <class Vec>
bool allFinite(const std::vector<Vec>& values, size_t& bad) {
    for (size_t i = 0; i < values.size(); ++i)
        for (int k = 0; k < Vec::length(); ++k)
            if (!std::isfinite(values[i][k])) {
                bad = i;
                return false;
            }
    return true;
}

} // namespace

Status validateMesh(const Mesh& mesh, const std::string& path) {
    if (mesh.indices.empty() || mesh.positions.empty())
        return inputError(path, "mesh has no triangles");
    if (mesh.indices.size() % 3 != 0) return inputError(path, "index count is not a multiple of 3");
    const size_t n = mesh.positions.size();
    for (size_t i = 0; i < mesh.indices.size(); ++i)
        if (mesh.indices[i] >= n)
            return inputError(path, "vertex index out of range",
                              "triangle " + std::to_string(i / 3));
    if (!mesh.normals.empty() && mesh.normals.size() != n)
        return inputError(path, "normal count differs from vertex count");
    if (!mesh.tangents.empty() && mesh.tangents.size() != n)
        return inputError(path, "tangent count differs from vertex count");
    for (const auto& uvs : mesh.uvSets)
        if (uvs.size() != n) return inputError(path, "UV count differs from vertex count");
    for (const auto& colors : mesh.colorSets)
        if (colors.size() != n) return inputError(path, "colour count differs from vertex count");
    const auto checkPerTriangle = [&](const std::vector<uint32_t>& ids, size_t names,
                                      const char* what) -> Status {
        if (ids.empty() && names == 0) return {};
        if (ids.size() != mesh.triangleCount())
            return inputError(path, std::string(what) + " count differs from triangle count");
        for (size_t t = 0; t < ids.size(); ++t)
            if (ids[t] >= names)
                return inputError(path, std::string(what) + " index out of range",
                                  "triangle " + std::to_string(t));
        return {};
    };
    MESO_TRY(checkPerTriangle(mesh.trianglePart, mesh.partNames.size(), "part"));
    MESO_TRY(checkPerTriangle(mesh.triangleMaterial, mesh.materials.size(), "material"));
    size_t bad = 0;
    if (!allFinite(mesh.positions, bad))
        return inputError(path, "NaN or infinite position", "vertex " + std::to_string(bad));
    if (!allFinite(mesh.normals, bad))
        return inputError(path, "NaN or infinite normal", "vertex " + std::to_string(bad));
    for (const auto& uvs : mesh.uvSets)
        if (!allFinite(uvs, bad))
            return inputError(path, "NaN or infinite UV", "vertex " + std::to_string(bad));
    return {};
}

std::vector<glm::vec3> computeVertexNormals(const Mesh& mesh) {
    std::vector<glm::vec3> normals(mesh.positions.size(), glm::vec3(0.0f));
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const uint32_t a = mesh.indices[3 * t], b = mesh.indices[3 * t + 1],
                       c = mesh.indices[3 * t + 2];
        // The cross product's length is twice the area: area weighting for free.
        const glm::vec3 n = glm::cross(mesh.positions[b] - mesh.positions[a],
                                       mesh.positions[c] - mesh.positions[a]);
        normals[a] += n;
        normals[b] += n;
        normals[c] += n;
    }
    for (glm::vec3& n : normals) {
        const float len = glm::length(n);
        n = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    return normals;
}

} // namespace meso
