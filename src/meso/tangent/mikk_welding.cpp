#include <meso/tangent/mikk_welding.h>

#include <meso/core/huge_pages.h>
#include <meso/core/parallel.h>

#include <bit>

namespace meso {

namespace {

constexpr int32_t kNoVertex = -1;

inline uint32_t floatBits(float x) { return std::bit_cast<uint32_t>(x + 0.0f); } // -0 → +0

inline uint64_t mix(uint64_t h, uint32_t v) {
    h ^= v;
    h *= 0x100000001b3ull;
    h ^= h >> 29;
    return h;
}

} // namespace

std::vector<int32_t> weldMikkVertices(const TangentMeshView& mesh, int32_t& count) {
    const size_t n = mesh.positions.size();
    std::vector<uint64_t> hashes;
    assignHugePages(hashes, n, uint64_t(0));
    parallelFor(n, 1 << 14, [&](size_t begin, size_t end) {
        for (size_t v = begin; v < end; ++v) {
            const glm::vec3 p = mesh.positions[v], q = mesh.normals[v];
            const glm::vec2 u = mesh.uvs[v];
            uint64_t h = 0xcbf29ce484222325ull;
            for (float x : {p.x, p.y, p.z, q.x, q.y, q.z, u.x, u.y}) h = mix(h, floatBits(x));
            hashes[v] = h * 0x9e3779b97f4a7c15ull;
        }
    });
    size_t capacity = 16;
    while (capacity < 2 * n) capacity *= 2;
    const size_t mask = capacity - 1;
    std::vector<int32_t> table, ids;
    assignHugePages(table, capacity, kNoVertex);
    assignHugePages(ids, n, 0);
    count = 0;
    auto same = [&](size_t a, size_t b) {
        return mesh.positions[a] == mesh.positions[b] && mesh.normals[a] == mesh.normals[b] &&
               mesh.uvs[a] == mesh.uvs[b];
    };
    for (size_t v = 0; v < n; ++v) {
        size_t h = size_t(hashes[v] >> 20) & mask;
        while (true) {
            const int32_t e = table[h];
            if (e == kNoVertex) {
                table[h] = int32_t(v);
                ids[v] = count++;
                break;
            }
            if (hashes[size_t(e)] == hashes[v] && same(size_t(e), v)) {
                ids[v] = ids[size_t(e)];
                break;
            }
            h = (h + 1) & mask;
        }
    }
    return ids;
}

} // namespace meso
