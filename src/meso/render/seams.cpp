#include <meso/render/seams.h>

#include <cstring>
#include <map>
#include <tuple>

namespace meso::render {

namespace {

using PositionKey = std::tuple<uint32_t, uint32_t, uint32_t>;

PositionKey keyOf(const glm::vec3& p) {
    uint32_t k[3];
    std::memcpy(k, &p, sizeof(k));
    return {k[0], k[1], k[2]};
}

} // namespace

std::vector<uint32_t> uvSeamEdges(const Mesh& mesh, int uvSet) {
    std::vector<uint32_t> out;
    if (uvSet < 0 || size_t(uvSet) >= mesh.uvSets.size()) return out;
    const std::vector<glm::vec2>& uv = mesh.uvSets[size_t(uvSet)];
    // Canonical position ids, so split vertices of one position share an id.
    std::map<PositionKey, uint32_t> ids;
    std::vector<uint32_t> positionId(mesh.vertexCount());
    for (size_t v = 0; v < mesh.vertexCount(); ++v)
        positionId[v] = ids.emplace(keyOf(mesh.positions[v]), uint32_t(ids.size())).first->second;
    struct Use {
        uint32_t a, b; // vertex indices, ordered like the key's position ids
        int count = 0;
        bool seam = false;
    };
    std::map<std::pair<uint32_t, uint32_t>, Use> edges;
    for (size_t t = 0; t < mesh.triangleCount(); ++t)
        for (int e = 0; e < 3; ++e) {
            uint32_t a = mesh.indices[3 * t + size_t(e)];
            uint32_t b = mesh.indices[3 * t + size_t((e + 1) % 3)];
            if (positionId[a] > positionId[b]) std::swap(a, b);
            Use& use = edges[{positionId[a], positionId[b]}];
            if (use.count == 0)
                use.a = a, use.b = b;
            else if (uv[a] != uv[use.a] || uv[b] != uv[use.b])
                use.seam = true;
            ++use.count;
        }
    for (const auto& [key, use] : edges)
        if (use.seam || use.count == 1) out.insert(out.end(), {use.a, use.b});
    return out;
}

} // namespace meso::render
