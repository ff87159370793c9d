#include <meso/tangent/tangent_agreement.h>

#include <meso/core/check.h>
#include <meso/tangent/tangent_space.h>

#include <cmath>

namespace meso {

TangentAgreement compareTangents(std::span<const glm::vec4> a, std::span<const glm::vec4> b) {
    MESO_CHECK(a.size() == b.size(), "tangent arrays must have equal sizes");
    TangentAgreement r;
    for (size_t i = 0; i < a.size(); ++i) {
        if ((a[i].w < 0) != (b[i].w < 0)) ++r.signMismatches;
        const glm::dvec3 x(a[i]), y(b[i]);
        const double lx = glm::length(x), ly = glm::length(y);
        if (!(lx > 0) || !(ly > 0)) {
            ++r.zeroLength;
            continue;
        }
        ++r.compared;
        // atan2 of |x × y| and x · y: accurate for tiny angles, unlike acos.
        const double angle = std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y));
        if (angle > r.maxAngleRadians) {
            r.maxAngleRadians = angle;
            r.worstCorner = i;
        }
    }
    return r;
}

Result<TangentAgreement> agreementWithMikkTSpace(const Mesh& mesh, int uvSet,
                                                 const std::string& path) {
    if (!mesh.hasTangents()) return inputError(path, "mesh has no tangents to compare");
    if (!mesh.hasNormals()) return inputError(path, "mesh has tangents but no normals");
    if (uvSet < 0 || uvSet >= int(mesh.uvSets.size()))
        return inputError(path, "mesh has no UV set " + std::to_string(uvSet));
    TangentMeshView view;
    view.positions = mesh.positions;
    view.normals = mesh.normals;
    view.uvs = mesh.uvSets[size_t(uvSet)];
    view.indices = mesh.indices;
    Result<std::vector<glm::vec4>> reference =
        computeCornerTangents(view, TangentMethod::kMikkTSpace);
    if (!reference) {
        Error e = reference.error();
        e.file = path;
        return e;
    }
    std::vector<glm::vec4> own(mesh.indices.size());
    for (size_t c = 0; c < own.size(); ++c) own[c] = mesh.tangents[mesh.indices[c]];
    return compareTangents(own, *reference);
}

} // namespace meso
