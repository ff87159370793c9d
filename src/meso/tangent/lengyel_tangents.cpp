// Lengyel, "Computing Tangent Space Basis Vectors for an Arbitrary Mesh" (Terathon, 2001):
// the 2×2 solve of the edge vectors against the UV deltas, Gram–Schmidt against N, per-vertex
// sums and the handedness test. Sums are kept per (vertex, UV orientation) so mirrored islands
// that share vertices on the mirror line do not cancel each other's tangents.
#include <meso/tangent/lengyel_tangents.h>

#include <meso/core/huge_pages.h>
#include <meso/core/parallel.h>

#include <cmath>
#include <cstdint>

namespace meso {

glm::vec3 lengyelFallbackTangent(const glm::vec3& normal) {
    const glm::vec3 a = glm::abs(normal);
    const glm::vec3 axis = a.x <= a.y && a.x <= a.z ? glm::vec3(1, 0, 0)
                           : a.y <= a.z             ? glm::vec3(0, 1, 0)
                                                    : glm::vec3(0, 0, 1);
    // |N × axis| ≥ sqrt(2/3) for a unit N, since |N_i| ≤ 1/sqrt(3) on the chosen axis.
    return glm::normalize(glm::cross(glm::cross(normal, axis), normal));
}

namespace {

struct TriangleFrame {
    glm::vec3 t{0.0f}, b{0.0f};
    bool valid = false;
    bool mirrored = false;
};

} // namespace

std::vector<glm::vec4> lengyelTangents(const TangentMeshView& mesh) {
    const size_t cornerCount = mesh.indices.size();
    std::vector<glm::vec4> out;
    assignHugePages(out, cornerCount, glm::vec4(0.0f));
    // Triangles as corner triples: quads fan-split 0-1-2, 0-2-3.
    std::vector<uint32_t> corners;
    reserveHugePages(corners, cornerCount * 3 / 2);
    if (mesh.faceSizes.empty()) {
        corners.resize(cornerCount);
        for (size_t i = 0; i < cornerCount; ++i) corners[i] = uint32_t(i);
    } else {
        uint32_t offset = 0;
        for (const uint8_t size : mesh.faceSizes) {
            for (uint32_t k = 0; k + 2 < size; ++k)
                corners.insert(corners.end(), {offset, offset + k + 1, offset + k + 2});
            offset += size;
        }
    }
    if (mesh.uvs.empty()) {
        for (size_t i = 0; i < cornerCount; ++i)
            out[i] = glm::vec4(lengyelFallbackTangent(mesh.normals[mesh.indices[i]]), 1.0f);
        return out;
    }
    const size_t triangleCount = corners.size() / 3;
    std::vector<TriangleFrame> frames;
    assignHugePages(frames, triangleCount, TriangleFrame{});
    parallelFor(triangleCount, 1 << 13, [&](size_t begin, size_t end) {
        for (size_t t = begin; t < end; ++t) {
            const uint32_t i0 = mesh.indices[corners[3 * t]], i1 = mesh.indices[corners[3 * t + 1]],
                           i2 = mesh.indices[corners[3 * t + 2]];
            const glm::dvec3 p0(mesh.positions[i0]);
            const glm::dvec3 e1 = glm::dvec3(mesh.positions[i1]) - p0;
            const glm::dvec3 e2 = glm::dvec3(mesh.positions[i2]) - p0;
            const glm::dvec2 uv0(mesh.uvs[i0]);
            const glm::dvec2 d1 = glm::dvec2(mesh.uvs[i1]) - uv0,
                             d2 = glm::dvec2(mesh.uvs[i2]) - uv0;
            const double det = d1.x * d2.y - d2.x * d1.y;
            const double area2 = glm::length(glm::cross(e1, e2));
            const double uvScale = glm::length(d1) * glm::length(d2);
            if (!(std::abs(det) > 1e-12 * uvScale) || !(area2 > 0.0)) continue;
            TriangleFrame& f = frames[t];
            f.t = glm::vec3((d2.y * e1 - d1.y * e2) / det);
            f.b = glm::vec3((d1.x * e2 - d2.x * e1) / det);
            f.mirrored = det < 0.0;
            f.valid = true;
        }
    });
    // Sums per (vertex, orientation), scattered in triangle order: deterministic.
    const size_t vertexCount = mesh.positions.size();
    std::vector<glm::vec3> sumT, sumB;
    assignHugePages(sumT, 2 * vertexCount, glm::vec3(0.0f));
    assignHugePages(sumB, 2 * vertexCount, glm::vec3(0.0f));
    for (size_t t = 0; t < triangleCount; ++t) {
        const TriangleFrame& f = frames[t];
        if (!f.valid) continue;
        for (int k = 0; k < 3; ++k) {
            const uint32_t v = mesh.indices[corners[3 * t + k]];
            const glm::vec3 n = mesh.normals[v];
            const glm::vec3 tp = f.t - glm::dot(n, f.t) * n;
            const float tp2 = glm::dot(tp, tp);
            if (!(tp2 > 0.0f)) continue;
            glm::vec3 bp = f.b - glm::dot(n, f.b) * n;
            bp -= (glm::dot(tp, bp) / tp2) * tp;
            const size_t key = 2 * size_t(v) + (f.mirrored ? 1 : 0);
            sumT[key] += tp;
            sumB[key] += bp;
        }
    }
    // Which orientation each corner belongs to: its triangle's (a quad's corners take the
    // first triangle that holds them).
    std::vector<int8_t> cornerMirrored;
    assignHugePages(cornerMirrored, cornerCount, int8_t(-1));
    for (size_t t = 0; t < triangleCount; ++t)
        for (int k = 0; k < 3; ++k) {
            int8_t& m = cornerMirrored[corners[3 * t + k]];
            if (m < 0 && frames[t].valid) m = frames[t].mirrored ? 1 : 0;
        }
    parallelFor(cornerCount, 1 << 14, [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            const uint32_t v = mesh.indices[i];
            const glm::vec3 n = mesh.normals[v];
            // A corner of a triangle without a UV frame takes whichever orientation its vertex
            // has (the unmirrored one first).
            int mirrored = cornerMirrored[i];
            if (mirrored < 0)
                mirrored = glm::dot(sumT[2 * size_t(v)], sumT[2 * size_t(v)]) > 0 ? 0 : 1;
            const size_t key = 2 * size_t(v) + size_t(mirrored);
            glm::vec3 t = sumT[key] - glm::dot(n, sumT[key]) * n;
            const float len = glm::length(t);
            if (!(len > 1e-20f) || !std::isfinite(len)) {
                out[i] = glm::vec4(lengyelFallbackTangent(n), 1.0f);
                continue;
            }
            t /= len;
            const float handedness = glm::dot(glm::cross(n, t), sumB[key]);
            out[i] = glm::vec4(t, handedness < 0.0f ? -1.0f : 1.0f);
        }
    });
    return out;
}

} // namespace meso
