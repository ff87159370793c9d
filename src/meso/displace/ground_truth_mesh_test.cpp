#include <meso/displace/ground_truth_mesh.h>
#include <meso_support/displace/test_height_maps.h>

#include <gtest/gtest.h>

#include <cmath>

namespace meso {
namespace {

TEST(GroundTruthMesh, OneVertexPerTexelDisplacedBelowThePlane) {
    Image image = makeTestHeightMap(TestHeightMap::kStep, 16);
    HeightField field{&image, HeightWrap::kRepeat};
    Result<Mesh> mesh = makeGroundTruthMesh(field, planeSurface(2.0f), {0.1f, 1.0f});
    ASSERT_TRUE(mesh.ok());
    ASSERT_EQ(mesh->vertexCount(), 16u * 16u);
    EXPECT_EQ(mesh->triangleCount(), 2u * 15u * 15u);
    // Texel (2, 5): floor, 0.1 below; texel (10, 5): plateau, on the plane.
    EXPECT_FLOAT_EQ(mesh->positions[5 * 16 + 2].z, -0.1f);
    EXPECT_FLOAT_EQ(mesh->positions[5 * 16 + 10].z, 0.0f);
    // Texel (0, 0) sits at uv (0.5/16, 1 - 0.5/16): the plane's top-left corner area.
    EXPECT_NEAR(mesh->positions[0].x, -1.0f + 1.0f / 16.0f, 1e-6f);
    EXPECT_NEAR(mesh->positions[0].y, 1.0f - 1.0f / 16.0f, 1e-6f);
}

TEST(GroundTruthMesh, FlatRegionNormalsPointOut) {
    Image image(8, 8, 1);
    Result<Mesh> mesh = makeGroundTruthMesh(HeightField{&image, HeightWrap::kRepeat},
                                            planeSurface(1.0f), {0.1f, 0.0f});
    ASSERT_TRUE(mesh.ok());
    for (const glm::vec3& n : mesh->normals) EXPECT_NEAR(n.z, 1.0f, 1e-6f);
}

TEST(GroundTruthMesh, CylinderVerticesMoveRadially) {
    Image image(8, 8, 1);
    for (float& h : image.values()) h = 0.5f;
    const float radius = 2.0f;
    Result<Mesh> mesh = makeGroundTruthMesh(HeightField{&image, HeightWrap::kRepeat},
                                            cylinderSurface(radius, 1.0f, 1.0f), {0.2f, 0.0f});
    ASSERT_TRUE(mesh.ok());
    for (const glm::vec3& p : mesh->positions) {
        float r = std::hypot(p.x, p.z + radius); // the axis is at z = -radius
        EXPECT_NEAR(r, radius + 0.1f, 1e-5f);
    }
}

TEST(GroundTruthMesh, TilesRepeatTheMap) {
    Image image = makeTestHeightMap(TestHeightMap::kStep, 8);
    Result<Mesh> mesh = makeGroundTruthMesh(HeightField{&image, HeightWrap::kRepeat},
                                            planeSurface(1.0f), {0.1f, 1.0f}, 2);
    ASSERT_TRUE(mesh.ok());
    ASSERT_EQ(mesh->vertexCount(), 16u * 16u);
    EXPECT_FLOAT_EQ(mesh->positions[3 * 16 + 5].z, mesh->positions[3 * 16 + 13].z);
    EXPECT_NEAR(mesh->uvSets[0].back().x, 2.0f * (15.5f / 16.0f), 1e-6f);
}

TEST(GroundTruthMesh, RejectsNonPositiveHeightScale) {
    Image image(8, 8, 1);
    Result<Mesh> mesh = makeGroundTruthMesh(HeightField{&image, HeightWrap::kRepeat},
                                            planeSurface(1.0f), {0.0f, 1.0f});
    ASSERT_FALSE(mesh.ok());
    EXPECT_EQ(mesh.error().problem, "height scale must be positive");
}

TEST(GroundTruthMesh, RejectsAMissingHeightMap) {
    Image empty;
    Result<Mesh> mesh = makeGroundTruthMesh(HeightField{&empty, HeightWrap::kRepeat},
                                            planeSurface(1.0f), {0.1f, 1.0f});
    ASSERT_FALSE(mesh.ok());
    EXPECT_EQ(mesh.error().problem, "ground truth needs a height map");
}

TEST(BaseMesh, TangentsFollowU) {
    Mesh mesh = makeBaseMesh(cylinderSurface(1.0f, 2.0f, 1.0f), 4);
    ASSERT_EQ(mesh.vertexCount(), 25u);
    for (size_t v = 0; v < mesh.vertexCount(); ++v) {
        EXPECT_NEAR(glm::dot(glm::vec3(mesh.tangents[v]), mesh.normals[v]), 0.0f, 1e-4f);
        EXPECT_NEAR(mesh.tangents[v].y, 0.0f, 1e-5f); // around the axis, along u
    }
}

TEST(BaseMesh, TrianglesFaceTheNormal) {
    Mesh mesh = makeBaseMesh(planeSurface(1.0f), 3);
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        glm::vec3 a = mesh.cornerPosition(3 * t), b = mesh.cornerPosition(3 * t + 1),
                  c = mesh.cornerPosition(3 * t + 2);
        EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f);
    }
}

} // namespace
} // namespace meso
