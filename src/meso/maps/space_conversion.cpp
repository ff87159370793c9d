// Object ↔ tangent space conversion of normal maps through MikkTSpace frames (Mikkelsen,
// "Simulation of Wrinkled Surfaces Revisited", 2008, §4: the per-pixel frame decoding).
#include <meso/maps/space_conversion.h>

#include <meso/core/check.h>
#include <meso/core/parallel.h>

#include <algorithm>
#include <cmath>

namespace meso {

size_t TexelCoverage::coveredCount() const {
    return size_t(
        std::count_if(triangle.begin(), triangle.end(), [](int32_t t) { return t >= 0; }));
}

TexelCoverage rasterizeUvTexels(const Mesh& mesh, int uvSet, int width, int height) {
    MESO_CHECK(uvSet >= 0 && uvSet < int(mesh.uvSets.size()), "UV set out of range");
    TexelCoverage c;
    c.width = width, c.height = height;
    c.triangle.assign(size_t(width) * size_t(height), -1);
    c.barycentric.assign(c.triangle.size(), glm::vec3(0.0f));
    const std::vector<glm::vec2>& uvs = mesh.uvSets[size_t(uvSet)];
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        // Texel-space corners: texel (x, y)'s centre is at (x, y).
        glm::dvec2 p[3];
        for (int k = 0; k < 3; ++k) {
            const glm::vec2 uv = uvs[mesh.indices[3 * t + size_t(k)]];
            p[k] = glm::dvec2(double(uv.x) * width - 0.5, (1.0 - double(uv.y)) * height - 0.5);
        }
        const double area =
            (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
        if (!(std::abs(area) > 1e-12)) continue;
        const int x0 = std::max(0, int(std::ceil(std::min({p[0].x, p[1].x, p[2].x}) - 1e-9)));
        const int x1 =
            std::min(width - 1, int(std::floor(std::max({p[0].x, p[1].x, p[2].x}) + 1e-9)));
        const int y0 = std::max(0, int(std::ceil(std::min({p[0].y, p[1].y, p[2].y}) - 1e-9)));
        const int y1 =
            std::min(height - 1, int(std::floor(std::max({p[0].y, p[1].y, p[2].y}) + 1e-9)));
        const double eps = 1e-9;
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const size_t i = size_t(y) * size_t(width) + size_t(x);
                if (c.triangle[i] >= 0) continue;
                const glm::dvec2 q(x, y);
                // Barycentrics from signed sub-triangle areas.
                const auto edge = [&](const glm::dvec2& a, const glm::dvec2& b) {
                    return ((b.x - a.x) * (q.y - a.y) - (q.x - a.x) * (b.y - a.y)) / area;
                };
                const double w0 = edge(p[1], p[2]), w1 = edge(p[2], p[0]), w2 = edge(p[0], p[1]);
                if (w0 < -eps || w1 < -eps || w2 < -eps) continue;
                c.triangle[i] = int32_t(t);
                c.barycentric[i] = glm::vec3(float(w0), float(w1), float(w2));
            }
    }
    return c;
}

SurfaceFrame texelFrame(const Mesh& mesh, const TexelCoverage& coverage, size_t texel) {
    const size_t t = size_t(coverage.triangle[texel]);
    glm::vec3 normals[3];
    glm::vec4 tangents[3];
    for (int k = 0; k < 3; ++k) {
        const uint32_t v = mesh.indices[3 * t + size_t(k)];
        normals[k] = mesh.normals[v];
        tangents[k] = mesh.tangents[v];
    }
    return interpolateFrame(normals, tangents, coverage.barycentric[texel]);
}

namespace {

template <class Convert>
Image convertTexels(const Image& normals, const Mesh& mesh, const TexelCoverage& coverage,
                    glm::vec3 uncovered, bool keepUncovered, Convert convert) {
    MESO_CHECK(mesh.hasNormals() && mesh.hasTangents(), "the mesh needs normals and tangents");
    MESO_CHECK(coverage.width == normals.width() && coverage.height == normals.height(),
               "coverage does not match the map's size");
    const int channels = normals.channels();
    Image out(normals.width(), normals.height(), 3);
    parallelFor(normals.pixelCount(), 4096, [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            const float* p = normals.data() + i * size_t(channels);
            const glm::vec3 n(p[0], p[1], p[2]);
            glm::vec3 r = uncovered;
            if (coverage.triangle[i] >= 0)
                r = convert(n, texelFrame(mesh, coverage, i));
            else if (keepUncovered)
                r = n;
            float* o = out.data() + 3 * i;
            o[0] = r.x, o[1] = r.y, o[2] = r.z;
        }
    });
    return out;
}

} // namespace

Image objectToTangentSpace(const Image& objectNormals, const Mesh& mesh,
                           const TexelCoverage& coverage, BitangentMode mode) {
    return convertTexels(
        objectNormals, mesh, coverage, glm::vec3(0, 0, 1), false,
        [mode](const glm::vec3& n, const SurfaceFrame& f) { return objectToTangent(n, f, mode); });
}

Image tangentToObjectSpace(const Image& tangentNormals, const Mesh& mesh,
                           const TexelCoverage& coverage, BitangentMode mode) {
    return convertTexels(
        tangentNormals, mesh, coverage, glm::vec3(0, 0, 1), false,
        [mode](const glm::vec3& n, const SurfaceFrame& f) { return tangentToObject(n, f, mode); });
}

} // namespace meso
