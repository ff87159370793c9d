#include <meso/mesh/uv_stats.h>

#include <gtest/gtest.h>

namespace meso {
namespace {

// A 2 × 2 quad grid (UVs 0, 1/2, 1), its triangles as given or doubled (a second copy on the
// same UVs), optionally moved by `shift`.
Mesh quadGrid(bool doubled, glm::vec2 shift = glm::vec2(0.0f)) {
    Mesh mesh;
    mesh.uvSets.resize(1);
    for (int j = 0; j <= 2; ++j)
        for (int i = 0; i <= 2; ++i) {
            mesh.positions.push_back(glm::vec3(float(i), float(j), 0.0f));
            mesh.uvSets[0].push_back(glm::vec2(float(i), float(j)) * 0.5f + shift);
        }
    for (int copy = 0; copy < (doubled ? 2 : 1); ++copy)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i) {
                const uint32_t a = uint32_t(j * 3 + i), b = a + 1, c = a + 4, d = a + 3;
                mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
            }
    return mesh;
}

// At 8 × 8 the quads' diagonals run through texel centres: those belong to one side only.
TEST(UvStats, SharedEdgesThroughTexelCentresAreNoOverlap) {
    const UvStats stats = computeUvStats(quadGrid(false), 0, 8);
    EXPECT_EQ(stats.coveredShare, 1.0);
    EXPECT_EQ(stats.overlappedShare, 0.0);
    EXPECT_EQ(stats.outsideShare, 0.0);
}

TEST(UvStats, TrianglesOnTheSameUvsOverlap) {
    const UvStats stats = computeUvStats(quadGrid(true), 0, 8);
    EXPECT_EQ(stats.coveredShare, 1.0);
    EXPECT_EQ(stats.overlappedShare, 1.0);
}

TEST(UvStats, AreaOutsideTheUnitSquareIsMeasured) {
    const UvStats stats = computeUvStats(quadGrid(false, {0.5f, 0.0f}), 0, 8);
    EXPECT_DOUBLE_EQ(stats.outsideShare, 0.5); // the right column of quads lies in u 1 .. 1.5
    EXPECT_DOUBLE_EQ(stats.coveredShare, 0.5);
    EXPECT_EQ(stats.overlappedShare, 0.0);
}

} // namespace
} // namespace meso
