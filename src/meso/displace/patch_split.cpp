#include <meso/displace/patch_split.h>

#include <meso/core/check.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace meso {

namespace {

uint64_t edgeKey(uint32_t a, uint32_t b) {
    return (uint64_t(std::min(a, b)) << 32) | uint64_t(std::max(a, b));
}

// True when vertex a comes first on an edge: by position, then by index, so that two
// triangles sharing the edge (even across a UV seam, with other indices) agree.
bool comesFirst(const Mesh& mesh, uint32_t a, uint32_t b) {
    const glm::vec3 &pa = mesh.positions[a], &pb = mesh.positions[b];
    if (pa.x != pb.x) return pa.x < pb.x;
    if (pa.y != pb.y) return pa.y < pb.y;
    if (pa.z != pb.z) return pa.z < pb.z;
    return a < b;
}

// Appends the vertex at barycentric weights (wa, wb, wc) of vertices a, b, c.
uint32_t appendVertex(Mesh& out, const Mesh& in, uint32_t a, uint32_t b, uint32_t c, float wa,
                      float wb, float wc) {
    auto mix = [&](const auto& values) { return wa * values[a] + wb * values[b] + wc * values[c]; };
    out.positions.push_back(mix(in.positions));
    if (in.hasNormals()) out.normals.push_back(mix(in.normals));
    for (size_t s = 0; s < in.uvSets.size(); ++s) out.uvSets[s].push_back(mix(in.uvSets[s]));
    if (in.hasTangents()) {
        glm::vec4 t = mix(in.tangents);
        t.w = t.w < 0 ? -1.0f : 1.0f;
        out.tangents.push_back(t);
    }
    return uint32_t(out.positions.size() - 1);
}

} // namespace

float longestEdgeTexels(const Mesh& mesh, int width, int height) {
    if (!mesh.hasUvs()) return 0;
    const glm::vec2 size{float(width), float(height)};
    const std::vector<glm::vec2>& uv = mesh.uvSets[0];
    float longest = 0;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const glm::vec2 d =
                (uv[mesh.indices[t + size_t(k)]] - uv[mesh.indices[t + size_t((k + 1) % 3)]]) *
                size;
            longest = std::max(longest, glm::length(d));
        }
    return longest;
}

uint64_t splitVertexCount(const Mesh& mesh, int n) {
    MESO_CHECK(n >= 1, "at least one split");
    std::unordered_map<uint64_t, bool> edges;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k)
            edges[edgeKey(mesh.indices[t + size_t(k)], mesh.indices[t + size_t((k + 1) % 3)])] =
                true;
    const uint64_t faces = mesh.indices.size() / 3, m = uint64_t(n);
    const uint64_t interior = m >= 2 ? faces * (m - 1) * (m - 2) / 2 : 0;
    return mesh.positions.size() + edges.size() * (m - 1) + interior;
}

Mesh splitTriangles(const Mesh& mesh, int n) {
    MESO_CHECK(n >= 1, "at least one split");
    if (n == 1) return mesh;
    Mesh out;
    out.positions = mesh.positions;
    out.normals = mesh.normals;
    out.uvSets = mesh.uvSets;
    out.tangents = mesh.tangents;
    // The n - 1 inner vertices of each edge, from its first end point (comesFirst) on.
    std::unordered_map<uint64_t, std::vector<uint32_t>> edgeVertices;
    auto edgeVertex = [&](uint32_t a, uint32_t b, int k) { // k / n of the way from a to b
        std::vector<uint32_t>& inner = edgeVertices[edgeKey(a, b)];
        const bool forward = comesFirst(mesh, a, b);
        if (inner.empty()) {
            const uint32_t first = forward ? a : b, second = forward ? b : a;
            for (int i = 1; i < n; ++i) {
                const float w = float(i) / float(n);
                inner.push_back(appendVertex(out, mesh, first, second, first, 1 - w, w, 0));
            }
        }
        return inner[size_t(forward ? k - 1 : n - k - 1)];
    };
    std::vector<uint32_t> grid; // row i (weight of b: i / n), column j (weight of c: j / n)
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        grid.assign(size_t(n + 1) * size_t(n + 1), 0);
        auto at = [&](int i, int j) -> uint32_t& {
            return grid[size_t(i) * size_t(n + 1) + size_t(j)];
        };
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) {
                const int k = n - i - j; // weight of a: k / n
                uint32_t v;
                if (i == 0 && j == 0)
                    v = a;
                else if (i == n)
                    v = b;
                else if (j == n)
                    v = c;
                else if (j == 0)
                    v = edgeVertex(a, b, i);
                else if (i == 0)
                    v = edgeVertex(a, c, j);
                else if (k == 0)
                    v = edgeVertex(b, c, j);
                else
                    v = appendVertex(out, mesh, a, b, c, float(k) / float(n), float(i) / float(n),
                                     float(j) / float(n));
                at(i, j) = v;
            }
        // Sub-triangles keep the winding of (a, b, c): moving along i goes towards b, along j
        // towards c.
        for (int i = 0; i < n; ++i)
            for (int j = 0; i + j < n; ++j) {
                out.indices.insert(out.indices.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
                if (i + j + 1 < n)
                    out.indices.insert(out.indices.end(),
                                       {at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
            }
    }
    return out;
}

} // namespace meso
