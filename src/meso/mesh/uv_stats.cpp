#include <meso/mesh/uv_stats.h>

#include <meso/core/check.h>

#include <algorithm>
#include <cmath>

namespace meso {

UvStats computeUvStats(const Mesh& mesh, int uvSet, int resolution) {
    MESO_CHECK(uvSet >= 0 && uvSet < int(mesh.uvSets.size()), "UV set out of range");
    const std::vector<glm::vec2>& uvs = mesh.uvSets[size_t(uvSet)];
    std::vector<uint8_t> hits(size_t(resolution) * size_t(resolution), 0);
    UvStats stats;
    double totalArea = 0, outsideArea = 0;
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::vec2 a = uvs[mesh.indices[3 * t]], b = uvs[mesh.indices[3 * t + 1]],
                        c = uvs[mesh.indices[3 * t + 2]];
        const float area2 = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        if (area2 == 0.0f) {
            ++stats.zeroUvAreaTriangles;
            continue;
        }
        totalArea += std::abs(area2) * 0.5;
        const glm::vec2 lo = glm::min(a, glm::min(b, c)), hi = glm::max(a, glm::max(b, c));
        if (lo.x < 0 || lo.y < 0 || hi.x > 1 || hi.y > 1) outsideArea += std::abs(area2) * 0.5;
        // Texel centres inside the triangle. A centre on an edge belongs to one side only (a
        // top-left style rule on the edge's direction in counter-clockwise order), so that the
        // shared edges of neighbouring triangles do not count as overlap.
        const int x0 = std::max(0, int(std::floor(lo.x * resolution - 0.5f)));
        const int x1 = std::min(resolution - 1, int(std::ceil(hi.x * resolution - 0.5f)));
        const int y0 = std::max(0, int(std::floor(lo.y * resolution - 0.5f)));
        const int y1 = std::min(resolution - 1, int(std::ceil(hi.y * resolution - 0.5f)));
        const float sign = area2 > 0 ? 1.0f : -1.0f;
        // Of the two triangles on an edge (opposite directions), exactly one owns its points.
        auto owns = [sign](glm::vec2 edge) {
            edge *= sign;
            return edge.y > 0 || (edge.y == 0 && edge.x < 0);
        };
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const glm::vec2 p((x + 0.5f) / resolution, (y + 0.5f) / resolution);
                const float w0 = sign * ((b.x - p.x) * (c.y - p.y) - (c.x - p.x) * (b.y - p.y));
                const float w1 = sign * ((c.x - p.x) * (a.y - p.y) - (a.x - p.x) * (c.y - p.y));
                const float w2 = sign * ((a.x - p.x) * (b.y - p.y) - (b.x - p.x) * (a.y - p.y));
                if (w0 < 0 || w1 < 0 || w2 < 0) continue;
                if ((w0 == 0 && !owns(c - b)) || (w1 == 0 && !owns(a - c)) ||
                    (w2 == 0 && !owns(b - a)))
                    continue;
                uint8_t& h = hits[size_t(y) * size_t(resolution) + size_t(x)];
                if (h < 2) ++h;
            }
    }
    size_t covered = 0, overlapped = 0;
    for (uint8_t h : hits) covered += h >= 1, overlapped += h >= 2;
    const double n = double(hits.size());
    stats.coveredShare = double(covered) / n;
    stats.overlappedShare = double(overlapped) / n;
    stats.outsideShare = totalArea > 0 ? outsideArea / totalArea : 0.0;
    return stats;
}

size_t countZeroAreaTriangles(const Mesh& mesh) {
    const Bounds bounds = computeBounds(mesh);
    const float diagonal2 = glm::dot(bounds.extent(), bounds.extent());
    size_t count = 0;
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::vec3 a = mesh.positions[mesh.indices[3 * t]],
                        b = mesh.positions[mesh.indices[3 * t + 1]],
                        c = mesh.positions[mesh.indices[3 * t + 2]];
        const float area2 = glm::length(glm::cross(b - a, c - a));
        if (area2 <= 1e-12f * diagonal2) ++count;
    }
    return count;
}

} // namespace meso
