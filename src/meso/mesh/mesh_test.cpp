#include <meso/mesh/mesh.h>

#include <meso/core/parallel.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>

namespace meso {

namespace {

// A wavy grid of side × side quads, two triangles each, in row order.
Mesh wavyGrid(int side) {
    Mesh mesh;
    for (int y = 0; y <= side; ++y)
        for (int x = 0; x <= side; ++x)
            mesh.positions.emplace_back(
                float(x), float(y), 0.3f * std::sin(0.7f * float(x)) * std::cos(0.9f * float(y)));
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
            const uint32_t a = uint32_t(y * (side + 1) + x), b = a + 1, c = a + uint32_t(side) + 2,
                           d = a + uint32_t(side) + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
        }
    return mesh;
}

// The serial loop computeVertexNormals must equal bit for bit.
std::vector<glm::vec3> serialNormals(const Mesh& mesh) {
    std::vector<glm::vec3> normals(mesh.positions.size(), glm::vec3(0.0f));
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const uint32_t* v = &mesh.indices[3 * t];
        const glm::vec3 n = glm::cross(mesh.positions[v[1]] - mesh.positions[v[0]],
                                       mesh.positions[v[2]] - mesh.positions[v[0]]);
        for (int k = 0; k < 3; ++k) normals[v[k]] += n;
    }
    for (glm::vec3& n : normals) {
        const float len = glm::length(n);
        n = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    return normals;
}

bool sameBits(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
    return a.size() == b.size() &&
           std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec3)) == 0;
}

} // namespace

TEST(Mesh, VertexNormalsOnAllCoresEqualTheSerialSumBitForBit) {
    // 400² quads: 160,801 vertices and 320,000 triangles, several blocks and chunks of the
    // parallel sum; rows meet across block edges.
    const Mesh grid = wavyGrid(400);
    const std::vector<glm::vec3> expected = serialNormals(grid);
    EXPECT_TRUE(sameBits(computeVertexNormals(grid), expected));
    {
        ThreadLimit one(1);
        EXPECT_TRUE(sameBits(computeVertexNormals(grid), expected));
    }
    // The triangles shuffled: every chunk reaches every block, so the serial loop runs; the
    // sums then come in the shuffled order, which the serial loop over that mesh also follows.
    Mesh shuffled = grid;
    std::vector<size_t> order(grid.triangleCount());
    std::iota(order.begin(), order.end(), size_t(0));
    std::shuffle(order.begin(), order.end(), std::mt19937(7));
    for (size_t t = 0; t < order.size(); ++t)
        std::copy_n(&grid.indices[3 * order[t]], 3, &shuffled.indices[3 * t]);
    EXPECT_TRUE(sameBits(computeVertexNormals(shuffled), serialNormals(shuffled)));
    // A vertex no triangle uses gets +z.
    Mesh unused = wavyGrid(2);
    unused.positions.emplace_back(5.0f, 5.0f, 5.0f);
    EXPECT_EQ(computeVertexNormals(unused).back(), glm::vec3(0, 0, 1));
}

TEST(Mesh, ChecksFindTheFirstBadEntryAtAnyThreadCount) {
    Mesh grid = wavyGrid(300); // 90,601 vertices, 180,000 triangles
    EXPECT_EQ(firstIndexOutOfRange(grid.indices, grid.vertexCount()), grid.indices.size());
    grid.indices[400000] = uint32_t(grid.vertexCount());
    grid.indices[500000] = uint32_t(grid.vertexCount()) + 7;
    grid.positions[70000].y = std::nanf("");
    grid.positions[80000].z = INFINITY;
    for (const int threads : {1, 0}) {
        ThreadLimit limit(threads);
        EXPECT_EQ(firstIndexOutOfRange(grid.indices, grid.vertexCount()), 400000u);
        EXPECT_EQ(firstNonFinite(grid.positions), 70000u);
        const Status s = validateMesh(grid, "grid.obj");
        ASSERT_FALSE(s.ok());
        EXPECT_EQ(s.error().problem, "vertex index out of range");
        EXPECT_EQ(s.error().place, "triangle 133333");
    }
    const Bounds b = computeBounds(wavyGrid(300));
    EXPECT_EQ(b.min.x, 0.0f);
    EXPECT_EQ(b.max.y, 300.0f);
}

} // namespace meso
