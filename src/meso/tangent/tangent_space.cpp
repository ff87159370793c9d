#include <meso/tangent/tangent_space.h>

#include <meso/core/check.h>
#include <meso/core/huge_pages.h>
#include <meso/core/parallel.h>
#include <meso/tangent/lengyel_tangents.h>
#include <meso/tangent/mikk_tangent_frames.h>

#include <cmath>
#include <cstring>

namespace meso {

const char* toString(TangentMethod method) {
    return method == TangentMethod::kMikkTSpace ? "mikktspace" : "lengyel";
}

namespace {

// The first i in [0, count) with bad(i), or count: chunks in parallel, the earliest wins.
template <class Bad>
size_t firstWhere(size_t count, const Bad& bad) {
    constexpr size_t kGrain = 1 << 16;
    std::vector<size_t> firsts(chunkCount(count, kGrain), count);
    parallelFor(count, kGrain, [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i)
            if (bad(i)) {
                firsts[begin / kGrain] = i;
                return;
            }
    });
    for (const size_t f : firsts)
        if (f < count) return f;
    return count;
}

template <class Vec>
size_t firstNonFinite(std::span<const Vec> values) {
    return firstWhere(values.size(), [&](size_t i) {
        for (int k = 0; k < Vec::length(); ++k)
            if (!std::isfinite(values[i][k])) return true;
        return false;
    });
}

} // namespace

Result<std::vector<glm::vec4>> computeCornerTangents(const TangentMeshView& mesh,
                                                     TangentMethod method) {
    MESO_CHECK(mesh.normals.size() == mesh.positions.size(), "one normal per vertex required");
    MESO_CHECK(mesh.uvs.empty() || mesh.uvs.size() == mesh.positions.size(),
               "one UV per vertex required");
    if (mesh.faceSizes.empty()) {
        MESO_CHECK(mesh.indices.size() % 3 == 0, "index count must be a multiple of 3");
    } else {
        size_t sum = 0;
        for (const uint8_t s : mesh.faceSizes) {
            MESO_CHECK(s == 3 || s == 4, "faces must have 3 or 4 corners");
            sum += s;
        }
        MESO_CHECK(sum == mesh.indices.size(), "face sizes must sum to the index count");
    }
    MESO_CHECK(firstWhere(mesh.indices.size(),
                          [&](size_t i) { return mesh.indices[i] >= mesh.positions.size(); }) ==
                   mesh.indices.size(),
               "vertex index out of range");

    if (method == TangentMethod::kMikkTSpace && mesh.uvs.empty())
        return inputError({}, "mesh has no UVs, which MikkTSpace needs; add UVs or use "
                              "--method lengyel (a fallback frame without UVs)");
    if (size_t bad = firstNonFinite(mesh.positions); bad < mesh.positions.size())
        return inputError({}, "NaN or infinite position", "vertex " + std::to_string(bad));
    if (size_t bad = firstNonFinite(mesh.normals); bad < mesh.normals.size())
        return inputError({}, "NaN or infinite normal", "vertex " + std::to_string(bad));
    if (size_t bad = firstNonFinite(mesh.uvs); bad < mesh.uvs.size())
        return inputError({}, "NaN or infinite UV", "vertex " + std::to_string(bad));

    // Unit normals (MikkTSpace assumes them). Values already of unit length are kept bit for
    // bit, so corners the input welds stay welded.
    auto lengthSquared = [&](size_t v) { return glm::dot(mesh.normals[v], mesh.normals[v]); };
    if (size_t bad =
            firstWhere(mesh.normals.size(), [&](size_t v) { return !(lengthSquared(v) > 1e-30f); });
        bad < mesh.normals.size())
        return inputError({}, "zero-length normal", "vertex " + std::to_string(bad));
    const bool allUnit = firstWhere(mesh.normals.size(), [&](size_t v) {
                             return std::abs(lengthSquared(v) - 1.0f) > 4e-7f;
                         }) == mesh.normals.size();
    std::vector<glm::vec3> normals;
    TangentMeshView view = mesh;
    if (!allUnit) {
        reserveHugePages(normals, mesh.normals.size());
        normals.assign(mesh.normals.begin(), mesh.normals.end());
        for (glm::vec3& n : normals) {
            const float len2 = glm::dot(n, n);
            if (std::abs(len2 - 1.0f) > 4e-7f) n /= std::sqrt(len2);
        }
        view.normals = normals;
    }

    std::vector<glm::vec4> tangents =
        method == TangentMethod::kMikkTSpace ? mikkTSpaceTangents(view) : lengyelTangents(view);
    // The reference can leave a tangent at zero (∂P/∂s parallel to N in the whole group);
    // glTF needs a unit tangent, so those corners get the fallback frame and keep their sign.
    for (size_t i = 0; i < tangents.size(); ++i) {
        const glm::vec3 t(tangents[i]);
        if (!(glm::dot(t, t) > 0.0f))
            tangents[i] =
                glm::vec4(lengyelFallbackTangent(view.normals[mesh.indices[i]]), tangents[i].w);
    }
    return tangents;
}

namespace {

// weldTangentCorners with the normals given separately (withTangents may have repaired them).
Mesh weldCorners(const Mesh& mesh, std::span<const glm::vec3> normals,
                 std::span<const glm::vec4> cornerTangents) {
    MESO_CHECK(cornerTangents.size() == mesh.indices.size(), "one tangent per corner required");
    Mesh out;
    out.uvSets.resize(mesh.uvSets.size());
    out.colorSets.resize(mesh.colorSets.size());
    // Triangles keep their order, so the per-triangle tables carry over as they are.
    out.partNames = mesh.partNames;
    out.trianglePart = mesh.trianglePart;
    out.materials = mesh.materials;
    out.triangleMaterial = mesh.triangleMaterial;
    assignHugePages(out.indices, mesh.indices.size(), 0u);
    reserveHugePages(out.tangents, mesh.vertexCount() + mesh.vertexCount() / 4);
    std::vector<int32_t> firstOut;
    assignHugePages(firstOut, mesh.vertexCount(), -1);
    std::vector<int32_t> nextOut; // per output vertex: the next one made from the same input
    std::vector<uint32_t> source; // per output vertex: the input vertex
    for (size_t c = 0; c < mesh.indices.size(); ++c) {
        const uint32_t v = mesh.indices[c];
        const glm::vec4& tangent = cornerTangents[c];
        int32_t o = firstOut[v], last = -1;
        while (o >= 0 && std::memcmp(&out.tangents[size_t(o)], &tangent, sizeof(glm::vec4)) != 0)
            last = o, o = nextOut[size_t(o)];
        if (o < 0) {
            o = int32_t(out.tangents.size());
            out.tangents.push_back(tangent);
            nextOut.push_back(-1);
            source.push_back(v);
            if (last >= 0)
                nextOut[size_t(last)] = o;
            else
                firstOut[v] = o;
        }
        out.indices[c] = uint32_t(o);
    }
    const size_t n = source.size();
    assignHugePages(out.positions, n, glm::vec3(0.0f));
    if (!normals.empty()) assignHugePages(out.normals, n, glm::vec3(0.0f));
    for (auto& set : out.uvSets) assignHugePages(set, n, glm::vec2(0.0f));
    for (auto& set : out.colorSets) set.assign(n, glm::vec4(0.0f));
    parallelFor(n, 1 << 14, [&](size_t begin, size_t end) {
        for (size_t o = begin; o < end; ++o) {
            const uint32_t v = source[o];
            out.positions[o] = mesh.positions[v];
            if (!normals.empty()) out.normals[o] = normals[v];
            for (size_t s = 0; s < mesh.uvSets.size(); ++s) out.uvSets[s][o] = mesh.uvSets[s][v];
            for (size_t s = 0; s < mesh.colorSets.size(); ++s)
                out.colorSets[s][o] = mesh.colorSets[s][v];
        }
    });
    return out;
}

} // namespace

Mesh weldTangentCorners(const Mesh& mesh, std::span<const glm::vec4> cornerTangents) {
    return weldCorners(mesh, mesh.normals, cornerTangents);
}

Result<Mesh> withTangents(const Mesh& mesh, TangentMethod method, int uvSet,
                          const std::string& path) {
    MESO_TRY(validateMesh(mesh, path));
    const bool noUvsAtAll = mesh.uvSets.empty();
    if (uvSet < 0 ||
        (uvSet >= int(mesh.uvSets.size()) && !(noUvsAtAll && method == TangentMethod::kLengyel))) {
        if (noUvsAtAll && method == TangentMethod::kMikkTSpace)
            return inputError(path, "mesh has no UVs, which MikkTSpace needs; add UVs or use "
                                    "--method lengyel (a fallback frame without UVs)");
        return inputError(path, "UV set " + std::to_string(uvSet) +
                                    " does not exist (the mesh has " +
                                    std::to_string(mesh.uvSets.size()) + ")");
    }
    // Normals: computed when missing, and zero-length ones replaced by the area-weighted normal
    // (a copy only when something changes).
    std::vector<glm::vec3> repaired;
    if (!mesh.hasNormals()) {
        repaired = computeVertexNormals(mesh);
    } else {
        std::vector<glm::vec3> computed;
        for (size_t v = 0; v < mesh.normals.size(); ++v)
            if (!(glm::dot(mesh.normals[v], mesh.normals[v]) > 1e-30f)) {
                if (computed.empty()) {
                    computed = computeVertexNormals(mesh);
                    repaired = mesh.normals;
                }
                repaired[v] = computed[v];
            }
    }
    TangentMeshView view;
    view.positions = mesh.positions;
    view.normals = repaired.empty() ? std::span<const glm::vec3>(mesh.normals) : repaired;
    if (!noUvsAtAll) view.uvs = mesh.uvSets[size_t(uvSet)];
    view.indices = mesh.indices;
    Result<std::vector<glm::vec4>> tangents = computeCornerTangents(view, method);
    if (!tangents) {
        Error e = tangents.error();
        e.file = path;
        return e;
    }
    return weldCorners(mesh, view.normals, *tangents);
}

} // namespace meso
