// Tangent frames without the reference: analytic answers (T along ∂P/∂u on parametric
// surfaces), invariants (orthonormal frames, exact sign flips on mirrored UVs), the reference's
// documented rules for quads and degenerate triangles, thread-count independence, re-indexing,
// and bad input.
#include <meso/core/parallel.h>
#include <meso_support/mesh/procedural.h>
#include <meso/tangent/lengyel_tangents.h>
#include <meso/tangent/tangent_agreement.h>
#include <meso/tangent/tangent_space.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <support/test_materials.h>

namespace meso {
namespace {

constexpr float kPi = 3.14159265358979323846f;

TangentMeshView viewOf(const Mesh& mesh) {
    TangentMeshView view;
    view.positions = mesh.positions;
    view.normals = mesh.normals;
    if (!mesh.uvSets.empty()) view.uvs = mesh.uvSets[0];
    view.indices = mesh.indices;
    return view;
}

std::vector<glm::vec4> tangentsOf(const Mesh& mesh, TangentMethod method) {
    Result<std::vector<glm::vec4>> r = computeCornerTangents(viewOf(mesh), method);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
    return r.ok() ? *r : std::vector<glm::vec4>{};
}

double angleBetween(const glm::vec3& a, const glm::vec3& b) {
    const glm::dvec3 x(a), y(b);
    return std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y));
}

// Largest angle between each corner's tangent and the analytic ∂P/∂u at its vertex, skipping
// corners where `skip` holds (poles).
template <class Du, class Skip>
double worstAngleToDu(const Mesh& mesh, const std::vector<glm::vec4>& tangents, Du du, Skip skip) {
    double worst = 0;
    for (size_t c = 0; c < mesh.indices.size(); ++c) {
        const uint32_t v = mesh.indices[c];
        if (skip(v)) continue;
        worst = std::max(worst, angleBetween(glm::vec3(tangents[c]), du(v)));
    }
    return worst;
}

glm::vec3 sphereDu(const Mesh& mesh, uint32_t v) {
    const float phi = 2.0f * kPi * mesh.uvSets[0][v].x;
    return glm::vec3(-std::sin(phi), std::cos(phi), 0.0f);
}

glm::vec3 torusDu(const Mesh& mesh, uint32_t v) {
    const float a = 2.0f * kPi * mesh.uvSets[0][v].x;
    return glm::vec3(-std::sin(a), std::cos(a), 0.0f);
}

// ---- Lengyel's method -----------------------------------------------------------------------

TEST(LengyelTangents, PlaneGivesPlusXAndPositiveSign) {
    const Mesh mesh = makePlaneGrid(5, 4, 2.0f);
    const std::vector<glm::vec4> t = tangentsOf(mesh, TangentMethod::kLengyel);
    for (const glm::vec4& v : t) {
        EXPECT_LT(angleBetween(glm::vec3(v), glm::vec3(1, 0, 0)), 1e-6);
        EXPECT_EQ(v.w, 1.0f);
    }
}

TEST(LengyelTangents, FramesAreOrthonormalOnTorus) {
    const Mesh mesh = makeTorus(1.0f, 0.35f, 40, 24);
    const std::vector<glm::vec4> t = tangentsOf(mesh, TangentMethod::kLengyel);
    for (size_t c = 0; c < t.size(); ++c) {
        const glm::vec3 n = mesh.normals[mesh.indices[c]], tt(t[c]);
        EXPECT_NEAR(glm::length(tt), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(tt, n), 0.0f, 1e-6f);
        EXPECT_TRUE(t[c].w == 1.0f || t[c].w == -1.0f);
        const glm::vec3 b = t[c].w * glm::cross(n, tt);
        EXPECT_NEAR(glm::length(b), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(b, tt), 0.0f, 1e-6f);
    }
}

// Worst angle between the tangents and the analytic ∂P/∂u on a sphere (poles skipped) and a
// torus, at a given grid resolution.
double sphereError(TangentMethod method, int rings) {
    const Mesh mesh = makeUvSphere(rings, 2 * rings);
    const std::vector<glm::vec4> t = tangentsOf(mesh, method);
    return worstAngleToDu(
        mesh, t, [&](uint32_t v) { return sphereDu(mesh, v); },
        [&](uint32_t v) { return std::abs(mesh.positions[v].z) > 0.999f; });
}

double torusError(TangentMethod method, int segments) {
    const Mesh mesh = makeTorus(1.0f, 0.35f, 2 * segments, segments);
    const std::vector<glm::vec4> t = tangentsOf(mesh, method);
    return worstAngleToDu(
        mesh, t, [&](uint32_t v) { return torusDu(mesh, v); }, [](uint32_t) { return false; });
}

// Per-triangle ∂P/∂u of a flat triangle is a chord direction, off the surface's ∂P/∂u by half
// the chord's turning angle: the error is first order in the grid spacing, so halving the
// spacing must halve it (ratio ≤ 0.6), and at 32 rings it is a few hundredths of a radian.
TEST(LengyelTangents, SphereTangentFollowsDuAndConverges) {
    const double coarse = sphereError(TangentMethod::kLengyel, 16);
    const double fine = sphereError(TangentMethod::kLengyel, 32);
    std::printf("lengyel sphere: worst angle to dP/du %.3g rad (16 rings), %.3g rad (32 rings)\n",
                coarse, fine);
    EXPECT_LT(fine, 0.06);
    EXPECT_LT(fine, 0.6 * coarse);
}

TEST(LengyelTangents, TorusTangentFollowsDuAndConverges) {
    const double coarse = torusError(TangentMethod::kLengyel, 16);
    const double fine = torusError(TangentMethod::kLengyel, 32);
    std::printf("lengyel torus: worst angle to dP/du %.3g rad (16), %.3g rad (32 segments)\n",
                coarse, fine);
    EXPECT_LT(fine, 0.06);
    EXPECT_LT(fine, 0.6 * coarse);
}

// Expected sign on the half-mirrored cylinder: columns left of the mirror line +1, right -1.
void expectCylinderSigns(const std::vector<glm::vec4>& t, int segments, int rings) {
    for (int j = 0; j < rings; ++j)
        for (int i = 0; i < segments; ++i) {
            const float expected = i < segments / 2 ? 1.0f : -1.0f;
            const size_t triangle = 2 * (size_t(j) * size_t(segments) + size_t(i));
            for (size_t c = 3 * triangle; c < 3 * triangle + 6; ++c)
                ASSERT_EQ(t[c].w, expected) << "column " << i << " ring " << j;
        }
}

TEST(LengyelTangents, SignFlipsExactlyOnMirroredHalf) {
    const Mesh mesh = makeCylinder(16, 3, true);
    expectCylinderSigns(tangentsOf(mesh, TangentMethod::kLengyel), 16, 3);
}

TEST(LengyelTangents, NoUvsGiveTheFallbackFrame) {
    Mesh mesh = makeUvSphere(8, 16);
    mesh.uvSets.clear();
    const std::vector<glm::vec4> t = tangentsOf(mesh, TangentMethod::kLengyel);
    for (size_t c = 0; c < t.size(); ++c) {
        const glm::vec3 n = mesh.normals[mesh.indices[c]];
        EXPECT_NEAR(glm::length(glm::vec3(t[c])), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(glm::vec3(t[c]), n), 0.0f, 1e-6f);
        EXPECT_EQ(t[c].w, 1.0f);
    }
}

TEST(LengyelTangents, FallbackIsNeverColinear) {
    for (const glm::vec3 n :
         {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, -1),
          glm::normalize(glm::vec3(1, 1, 1)), glm::normalize(glm::vec3(0, 1, 1))}) {
        const glm::vec3 t = lengyelFallbackTangent(n);
        EXPECT_NEAR(glm::length(t), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(t, n), 0.0f, 1e-6f);
    }
}

// ---- MikkTSpace, analytic and documented behaviour -----------------------------------------

TEST(MikkTSpaceTangents, PlaneGivesPlusXAndPositiveSign) {
    const std::vector<glm::vec4> t = tangentsOf(makePlaneGrid(4, 3), TangentMethod::kMikkTSpace);
    for (const glm::vec4& v : t) {
        EXPECT_LT(angleBetween(glm::vec3(v), glm::vec3(1, 0, 0)), 1e-6);
        EXPECT_NEAR(glm::length(glm::vec3(v)), 1.0f, 1e-6f);
        EXPECT_EQ(v.w, 1.0f);
    }
}

TEST(MikkTSpaceTangents, SignFlipsExactlyOnMirroredHalf) {
    const Mesh mesh = makeCylinder(16, 3, true);
    expectCylinderSigns(tangentsOf(mesh, TangentMethod::kMikkTSpace), 16, 3);
}

TEST(MikkTSpaceTangents, SphereAndTorusTangentsFollowDuAndConverge) {
    const double sphereCoarse = sphereError(TangentMethod::kMikkTSpace, 16);
    const double sphereFine = sphereError(TangentMethod::kMikkTSpace, 32);
    const double torusCoarse = torusError(TangentMethod::kMikkTSpace, 16);
    const double torusFine = torusError(TangentMethod::kMikkTSpace, 32);
    std::printf("mikktspace: worst angle to dP/du, sphere %.3g / %.3g rad, torus %.3g / %.3g rad\n",
                sphereCoarse, sphereFine, torusCoarse, torusFine);
    EXPECT_LT(sphereFine, 0.06);
    EXPECT_LT(sphereFine, 0.6 * sphereCoarse);
    EXPECT_LT(torusFine, 0.06);
    EXPECT_LT(torusFine, 0.6 * torusCoarse);
}

TEST(MikkTSpaceTangents, IdenticalAtAnyThreadCount) {
    const size_t triangles = std::getenv("MESO_SANITIZED") ? 20000 : 200000;
    const Mesh mesh = makeNoisyIslandMesh(triangles, 5, 9);
    std::vector<glm::vec4> one, two, three;
    {
        ThreadLimit limit(1);
        one = tangentsOf(mesh, TangentMethod::kMikkTSpace);
    }
    {
        ThreadLimit limit(2);
        two = tangentsOf(mesh, TangentMethod::kMikkTSpace);
    }
    {
        ThreadLimit limit(3);
        three = tangentsOf(mesh, TangentMethod::kMikkTSpace);
    }
    ASSERT_EQ(one.size(), two.size());
    EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(glm::vec4)), 0);
    EXPECT_EQ(std::memcmp(one.data(), three.data(), one.size() * sizeof(glm::vec4)), 0);
}

// One quad whose UV diagonal split gives triangles of opposite UV orientation: the reference
// forces both to the orientation of the triangle with the larger UV area.
TEST(MikkTSpaceTangents, QuadWithMixedUvOrientationTakesTheLargerTriangles) {
    const std::vector<glm::vec3> positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.2f}, {0, 1, 0}};
    const std::vector<glm::vec3> normals(4, glm::vec3(0, 0, 1));
    // Diagonal 0–2 is the shorter in UV; triangle (0,1,2) has area +0.3, (0,2,3) area −0.05.
    const std::vector<glm::vec2> uvs = {{0, 0}, {1, 0}, {0.4f, 0.6f}, {0.6f, 0.7f}};
    const std::vector<uint32_t> indices = {0, 1, 2, 3};
    const std::vector<uint8_t> sizes = {4};
    const TangentMeshView view{positions, normals, uvs, indices, sizes};
    const std::vector<glm::vec4> t = *computeCornerTangents(view, TangentMethod::kMikkTSpace);
    for (const glm::vec4& v : t) EXPECT_EQ(v.w, 1.0f);
}

// A quad with two equal corner positions is one healthy triangle plus a degenerate one; the
// fourth corner takes the frame of the healthy corner at the same position.
TEST(MikkTSpaceTangents, QuadWithOneDegenerateTriangleCopiesInsideTheQuad) {
    const std::vector<glm::vec3> positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 0}};
    const std::vector<glm::vec3> normals(4, glm::vec3(0, 0, 1));
    const std::vector<glm::vec2> uvs = {{0, 0}, {1, 0}, {1, 1}, {0.9f, 1}};
    const std::vector<uint32_t> indices = {0, 1, 2, 3};
    const std::vector<uint8_t> sizes = {4};
    const TangentMeshView view{positions, normals, uvs, indices, sizes};
    const std::vector<glm::vec4> t = *computeCornerTangents(view, TangentMethod::kMikkTSpace);
    EXPECT_EQ(t[3], t[2]);
    EXPECT_LT(angleBetween(glm::vec3(t[0]), glm::vec3(1, 0, 0)), 1e-6);
}

// A triangle with two equal positions takes, per corner, the frame of a healthy corner at the
// same welded vertex; one with no such corner keeps the reference's default T = +X, w = −1.
TEST(MikkTSpaceTangents, DegenerateTriangleTakesItsNeighboursFrames) {
    Mesh mesh = makePlaneGrid(2, 2);
    // Corners 0 and 4 are grid vertices; the third corner repeats vertex 4's position.
    mesh.positions.push_back(mesh.positions[4]);
    mesh.normals.push_back(mesh.normals[4]);
    mesh.uvSets[0].push_back(glm::vec2(0.3f, 0.9f));
    mesh.indices.insert(mesh.indices.end(), {0, 4, 9});
    const std::vector<glm::vec4> t = tangentsOf(mesh, TangentMethod::kMikkTSpace);
    const size_t c = mesh.indices.size() - 3;
    EXPECT_EQ(t[c], glm::vec4(1, 0, 0, 1));      // vertex 0: the grid's frame
    EXPECT_EQ(t[c + 1], glm::vec4(1, 0, 0, 1));  // vertex 4: the grid's frame
    EXPECT_EQ(t[c + 2], glm::vec4(1, 0, 0, -1)); // welded to nothing healthy: the default
}

// A triangle without UV area adds nothing to the average and takes its group's frame.
TEST(MikkTSpaceTangents, ZeroUvAreaTriangleTakesItsGroupsFrame) {
    Mesh mesh = makePlaneGrid(3, 3);
    for (glm::vec3& p : mesh.positions) p.z = 0.3f * p.x * p.y;
    mesh.normals = computeVertexNormals(mesh);
    mesh.uvSets[0][5] = mesh.uvSets[0][6]; // collapses the UVs of triangles around vertex 5
    const std::vector<glm::vec4> t = tangentsOf(mesh, TangentMethod::kMikkTSpace);
    for (const glm::vec4& v : t) {
        EXPECT_NEAR(glm::length(glm::vec3(v)), 1.0f, 1e-6f);
        EXPECT_EQ(v.w, 1.0f);
    }
}

// ---- withTangents and re-indexing ----------------------------------------------------------

TEST(WithTangents, PlaneNeedsNoSplits) {
    const Mesh mesh = makePlaneGrid(4, 4);
    const Result<Mesh> out = withTangents(mesh, TangentMethod::kMikkTSpace);
    ASSERT_TRUE(out.ok());
    EXPECT_EQ(out->vertexCount(), mesh.vertexCount());
    for (size_t c = 0; c < mesh.indices.size(); ++c)
        ASSERT_EQ(out->positions[out->indices[c]], mesh.positions[mesh.indices[c]]);
}

TEST(WithTangents, MirrorLineVerticesAreSplit) {
    const int segments = 16, rings = 3;
    const Mesh mesh = makeCylinder(segments, rings, true);
    const Result<Mesh> out = withTangents(mesh, TangentMethod::kMikkTSpace);
    ASSERT_TRUE(out.ok());
    // The column at the mirror line (shared by both halves) splits by sign; nothing else does.
    EXPECT_EQ(out->vertexCount(), mesh.vertexCount() + size_t(rings + 1));
}

TEST(WithTangents, PartsMaterialsAndColoursCarryOver) {
    // The baker sees the low mesh after withTangents: its bake groups need the parts, and
    // split vertices need their colours.
    const int segments = 16, rings = 3;
    Mesh mesh = makeCylinder(segments, rings, true);
    mesh.partNames = {"a_low", "b_low"};
    mesh.materials = {namedMaterial("m0", glm::vec4(1.0f), ""),
                      namedMaterial("m1", glm::vec4(0.5f), "")};
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        mesh.trianglePart.push_back(uint32_t(t % 2));
        mesh.triangleMaterial.push_back(uint32_t(t % 3 == 0));
    }
    mesh.colorSets.resize(1);
    for (size_t v = 0; v < mesh.vertexCount(); ++v)
        mesh.colorSets[0].push_back(glm::vec4(float(v), 0.25f, 0.5f, 1.0f));
    const Result<Mesh> out = withTangents(mesh, TangentMethod::kMikkTSpace);
    ASSERT_TRUE(out.ok());
    ASSERT_GT(out->vertexCount(), mesh.vertexCount()); // some vertices were split
    EXPECT_EQ(out->partNames, mesh.partNames);
    EXPECT_EQ(out->trianglePart, mesh.trianglePart);
    EXPECT_EQ(out->triangleMaterial, mesh.triangleMaterial);
    ASSERT_EQ(out->materials.size(), 2u);
    EXPECT_EQ(out->materials[1].name, "m1");
    ASSERT_EQ(out->colorSets.size(), 1u);
    ASSERT_EQ(out->colorSets[0].size(), out->vertexCount());
    for (size_t c = 0; c < mesh.indices.size(); ++c)
        ASSERT_EQ(out->colorSets[0][out->indices[c]], mesh.colorSets[0][mesh.indices[c]]) << c;
}

TEST(WithTangents, EveryCornerKeepsItsAttributesAndTangent) {
    const Mesh mesh = makeUvSphere(10, 20);
    const std::vector<glm::vec4> corner = tangentsOf(mesh, TangentMethod::kMikkTSpace);
    const Result<Mesh> out = withTangents(mesh, TangentMethod::kMikkTSpace);
    ASSERT_TRUE(out.ok());
    ASSERT_EQ(out->indices.size(), mesh.indices.size());
    for (size_t c = 0; c < mesh.indices.size(); ++c) {
        const uint32_t a = mesh.indices[c], b = out->indices[c];
        ASSERT_EQ(out->positions[b], mesh.positions[a]);
        ASSERT_EQ(out->normals[b], mesh.normals[a]);
        ASSERT_EQ(out->uvSets[0][b], mesh.uvSets[0][a]);
        ASSERT_EQ(out->tangents[b], corner[c]);
    }
}

TEST(WithTangents, ComputesNormalsWhenMissing) {
    Mesh mesh = makeUvSphere(8, 16);
    mesh.normals.clear();
    const Result<Mesh> out = withTangents(mesh, TangentMethod::kMikkTSpace);
    ASSERT_TRUE(out.ok());
    ASSERT_TRUE(out->hasNormals());
    for (size_t v = 0; v < out->vertexCount(); ++v)
        EXPECT_NEAR(glm::dot(glm::vec3(out->tangents[v]), out->normals[v]), 0.0f, 1e-5f);
}

TEST(WithTangents, AgreementWithMikkTSpaceOfItsOwnOutputIsExact) {
    const Result<Mesh> out =
        withTangents(makeNoisyIslandMesh(5000, 3, 1), TangentMethod::kMikkTSpace);
    ASSERT_TRUE(out.ok());
    const Result<TangentAgreement> a = agreementWithMikkTSpace(*out);
    ASSERT_TRUE(a.ok());
    EXPECT_EQ(a->maxAngleRadians, 0.0);
    EXPECT_EQ(a->signMismatches, 0u);
}

TEST(WithTangents, LengyelDisagreesWithMikkTSpaceMeasurably) {
    const Result<Mesh> out = withTangents(makeNoisyIslandMesh(5000, 3, 1), TangentMethod::kLengyel);
    ASSERT_TRUE(out.ok());
    const Result<TangentAgreement> a = agreementWithMikkTSpace(*out);
    ASSERT_TRUE(a.ok());
    // The comparison can fail: the textbook frames differ from MikkTSpace's by far more than
    // the 1e-4 rad the reference tests allow.
    EXPECT_GT(a->maxAngleRadians, 1e-3);
}

// ---- bad input -----------------------------------------------------------------------------

TEST(TangentBadInput, NoUvsIsAnErrorForMikkTSpaceWithAHint) {
    Mesh mesh = makeUvSphere(4, 8);
    mesh.uvSets.clear();
    const Result<Mesh> out = withTangents(mesh, TangentMethod::kMikkTSpace, 0, "ball.obj");
    ASSERT_FALSE(out.ok());
    EXPECT_NE(out.error().problem.find("no UVs"), std::string::npos);
    EXPECT_NE(out.error().problem.find("--method lengyel"), std::string::npos);
    EXPECT_EQ(out.error().file, "ball.obj");
    EXPECT_EQ(out.error().kind, ErrorKind::kInput);
}

TEST(TangentBadInput, NoUvsWithLengyelUsesTheFallback) {
    Mesh mesh = makeUvSphere(4, 8);
    mesh.uvSets.clear();
    const Result<Mesh> out = withTangents(mesh, TangentMethod::kLengyel);
    ASSERT_TRUE(out.ok());
    for (const glm::vec4& t : out->tangents) EXPECT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-6f);
}

TEST(TangentBadInput, MissingUvSetIsAnError) {
    const Result<Mesh> out = withTangents(makePlaneGrid(2, 2), TangentMethod::kLengyel, 2, "p.obj");
    ASSERT_FALSE(out.ok());
    EXPECT_NE(out.error().problem.find("UV set 2 does not exist"), std::string::npos);
}

TEST(TangentBadInput, NanNormalIsAnError) {
    Mesh mesh = makePlaneGrid(2, 2);
    mesh.normals[3].y = std::numeric_limits<float>::quiet_NaN();
    const Result<std::vector<glm::vec4>> r =
        computeCornerTangents(viewOf(mesh), TangentMethod::kMikkTSpace);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().problem.find("normal"), std::string::npos);
    EXPECT_EQ(r.error().place, "vertex 3");
    EXPECT_FALSE(withTangents(mesh, TangentMethod::kMikkTSpace).ok());
}

TEST(TangentBadInput, NanUvIsAnError) {
    Mesh mesh = makePlaneGrid(2, 2);
    mesh.uvSets[0][1].x = std::numeric_limits<float>::infinity();
    const Result<std::vector<glm::vec4>> r =
        computeCornerTangents(viewOf(mesh), TangentMethod::kLengyel);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().problem.find("UV"), std::string::npos);
    EXPECT_EQ(r.error().place, "vertex 1");
}

TEST(TangentBadInput, ZeroLengthNormalIsAnErrorInTheCornerApi) {
    Mesh mesh = makePlaneGrid(2, 2);
    mesh.normals[4] = glm::vec3(0.0f);
    const Result<std::vector<glm::vec4>> r =
        computeCornerTangents(viewOf(mesh), TangentMethod::kMikkTSpace);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().problem.find("zero-length normal"), std::string::npos);
}

TEST(TangentBadInput, ZeroLengthNormalIsReplacedByWithTangents) {
    Mesh mesh = makePlaneGrid(2, 2);
    mesh.normals[4] = glm::vec3(0.0f);
    for (const TangentMethod method : {TangentMethod::kMikkTSpace, TangentMethod::kLengyel}) {
        const Result<Mesh> out = withTangents(mesh, method);
        ASSERT_TRUE(out.ok());
        for (size_t v = 0; v < out->vertexCount(); ++v) {
            EXPECT_EQ(out->normals[v], glm::vec3(0, 0, 1));
            EXPECT_EQ(out->tangents[v], glm::vec4(1, 0, 0, 1));
        }
    }
}

} // namespace
} // namespace meso
