#include <meso/displace/ground_truth_mesh.h>

#include <meso/core/check.h>

#include <cmath>

namespace meso {

ParametricSurface planeSurface(float sizeMeshUnits) {
    return ParametricSurface{
        [sizeMeshUnits](glm::vec2 uv) { return glm::vec3((uv - 0.5f) * sizeMeshUnits, 0.0f); },
        [](glm::vec2) { return glm::vec3(0, 0, 1); }};
}

ParametricSurface cylinderSurface(float radius, float angleRadians, float length) {
    auto normal = [angleRadians](glm::vec2 uv) {
        float a = (uv.x - 0.5f) * angleRadians;
        return glm::vec3(std::sin(a), 0.0f, std::cos(a));
    };
    return ParametricSurface{[=](glm::vec2 uv) {
                                 return radius * normal(uv) +
                                        glm::vec3(0, (uv.y - 0.5f) * length, 0) -
                                        glm::vec3(0, 0, radius);
                             },
                             normal};
}

Result<Mesh> makeGroundTruthMesh(const HeightField& field, const ParametricSurface& surface,
                                 const Displacement& displacement, int tiles) {
    MESO_CHECK(tiles >= 1, "at least one tile");
    if (field.heights == nullptr || field.heights->empty())
        return inputError("", "ground truth needs a height map");
    if (!(displacement.heightScaleMeshUnits > 0))
        return inputError("", "height scale must be positive");
    const int w = field.width(), h = field.height();
    const int nx = w * tiles, ny = h * tiles;
    Mesh mesh;
    mesh.uvSets.resize(1);
    mesh.positions.reserve(size_t(nx) * size_t(ny));
    for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
            glm::vec2 uv((float(i) + 0.5f) / float(nx), 1.0f - (float(j) + 0.5f) / float(ny));
            float offset = (field.texel(i % w, j % h) - displacement.baseHeight) *
                           displacement.heightScaleMeshUnits;
            mesh.positions.push_back(surface.position(uv) + offset * surface.normal(uv));
            mesh.uvSets[0].push_back(uv * float(tiles));
        }
    }
    for (int j = 0; j + 1 < ny; ++j) {
        for (int i = 0; i + 1 < nx; ++i) {
            uint32_t a = uint32_t(j * nx + i), b = a + 1, c = a + uint32_t(nx), d = c + 1;
            // Row j + 1 is lower (smaller v): a-c-d and a-d-b are counter-clockwise seen from +z.
            mesh.indices.insert(mesh.indices.end(), {a, c, d, a, d, b});
        }
    }
    mesh.normals = computeVertexNormals(mesh);
    return mesh;
}

Mesh makeBaseMesh(const ParametricSurface& surface, int cells, int tiles) {
    MESO_CHECK(cells >= 1 && tiles >= 1, "at least one cell and one tile");
    Mesh mesh;
    mesh.uvSets.resize(1);
    const float step = 1e-3f;
    for (int j = 0; j <= cells; ++j) {
        for (int i = 0; i <= cells; ++i) {
            glm::vec2 uv(float(i) / float(cells), float(j) / float(cells));
            mesh.positions.push_back(surface.position(uv));
            mesh.normals.push_back(glm::normalize(surface.normal(uv)));
            mesh.uvSets[0].push_back(uv * float(tiles));
            glm::vec3 du = surface.position(uv + glm::vec2(step, 0)) -
                           surface.position(uv - glm::vec2(step, 0));
            mesh.tangents.push_back(glm::vec4(glm::normalize(du), 1.0f));
        }
    }
    for (int j = 0; j < cells; ++j) {
        for (int i = 0; i < cells; ++i) {
            uint32_t a = uint32_t(j * (cells + 1) + i), b = a + 1, c = a + uint32_t(cells + 1),
                     d = c + 1;
            // Row j + 1 has larger v (up): a-b-d and a-d-c are counter-clockwise from +z.
            mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
        }
    }
    return mesh;
}

} // namespace meso
