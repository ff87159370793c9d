// Bake groups against the must-show case: two bumpy parts that interpenetrate over the same
// flat low patch. Without matching, part A's texels show part B's bumps; with --match name
// every texel of A is, byte for byte, the texel of A baked alone with only its own high mesh.
#include <meso/bake/bake_groups.h>

#include <meso/bake/cage_distances.h>

#include "support/bake_test_meshes.h"
#include <meso/tangent/tangent_space.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

namespace meso {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// The flat low patch [0, 1]² at z = 0, its UVs squeezed into [u0, u0 + 0.45] × [0, 1].
Mesh lowPatch(float u0) {
    Mesh m = test::makeHeightGrid(
        4, 0, 0, 1, 1, [](float, float) { return 0.0f; },
        [](float, float) { return glm::vec2(0); });
    for (glm::vec2& uv : m.uvSets[0]) uv.x = u0 + 0.45f * uv.x;
    return m;
}

// Bumps of amplitude 0.03 around z = 0 with `waves` crests per unit along x and y.
Mesh bumpyPatch(float waves, float phase) {
    const float k = 2 * kPi * waves;
    return test::makeHeightGrid(
        96, 0, 0, 1, 1,
        [=](float x, float y) { return 0.03f * std::sin(k * x + phase) * std::sin(k * y); },
        [=](float x, float y) {
            return glm::vec2(0.03f * k * std::cos(k * x + phase) * std::sin(k * y),
                             0.03f * k * std::sin(k * x + phase) * std::cos(k * y));
        });
}

// `a` then `b` in one mesh, their triangles in parts named nameA and nameB.
Mesh joined(const Mesh& a, const Mesh& b, const std::string& nameA, const std::string& nameB) {
    Mesh m = a;
    const uint32_t offset = uint32_t(a.vertexCount());
    m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
    m.normals.insert(m.normals.end(), b.normals.begin(), b.normals.end());
    m.uvSets[0].insert(m.uvSets[0].end(), b.uvSets[0].begin(), b.uvSets[0].end());
    for (uint32_t i : b.indices) m.indices.push_back(i + offset);
    m.partNames = {nameA, nameB};
    m.trianglePart.assign(a.triangleCount(), 0);
    m.trianglePart.resize(m.triangleCount(), 1);
    return m;
}

Mesh withMikk(const Mesh& mesh) {
    Result<Mesh> m = withTangents(mesh, TangentMethod::kMikkTSpace);
    EXPECT_TRUE(m.ok());
    return m.ok() ? std::move(*m) : mesh;
}

RayScene sceneOf(const Mesh& high) {
    Result<RayScene> s = RayScene::build(high, "high");
    EXPECT_TRUE(s.ok());
    return std::move(*s);
}

// The groups' scenes over one copy of `high` (buildGroupScenes).
std::vector<RayScene> scenesOf(const Mesh& high, const std::vector<BakeGroup>& groups,
                               const RaySceneOptions& options = {}) {
    Mesh copy;
    copy.positions = high.positions, copy.normals = high.normals, copy.indices = high.indices;
    Result<std::vector<RayScene>> s = buildGroupScenes(std::move(copy), groups, "high", options);
    EXPECT_TRUE(s.ok());
    return s.ok() ? std::move(*s) : std::vector<RayScene>{};
}

// A group's triangles as a mesh of their own (the vertices they use, in first-use order, with
// the whole high's normals): how each group's scene was built before the groups shared one.
Mesh ownMesh(const Mesh& high, const std::vector<uint32_t>& triangles) {
    const std::vector<glm::vec3> normals =
        high.hasNormals() ? high.normals : computeVertexNormals(high);
    Mesh part;
    std::vector<uint32_t> remap(high.positions.size(), ~0u);
    for (const uint32_t t : triangles)
        for (int k = 0; k < 3; ++k) {
            const uint32_t v = high.indices[3 * size_t(t) + size_t(k)];
            if (remap[v] == ~0u) {
                remap[v] = uint32_t(part.positions.size());
                part.positions.push_back(high.positions[v]);
                part.normals.push_back(normals[v]);
            }
            part.indices.push_back(remap[v]);
        }
    return part;
}

BakeOptions groupOptions() {
    BakeOptions o;
    o.width = o.height = 64;
    o.maps = {BakeMap::kNormal, BakeMap::kDisplacement, BakeMap::kObjectNormal};
    return o;
}

struct TwoParts {
    Mesh lowA = lowPatch(0.02f), lowB = lowPatch(0.53f);
    Mesh highA = bumpyPatch(3, 0), highB = bumpyPatch(5, 1.3f);
    Mesh low = withMikk(joined(lowA, lowB, "Crate_LOW", "lid_lo"));
    Mesh high = joined(highA, highB, "crate_high", "Lid_HI");
    CageCorners cage = extrudedCage(low, 0.1f);
};

// Whether texel t of every map of `a` and `b` holds the same bytes.
bool sameTexel(const BakeOutput& a, const BakeOutput& b, size_t t) {
    for (size_t m = 0; m < a.maps.size(); ++m) {
        const size_t ch = size_t(a.maps[m].channels());
        if (std::memcmp(a.maps[m].data() + t * ch, b.maps[m].data() + t * ch, ch * sizeof(float)))
            return false;
    }
    return true;
}

TEST(BakeGroups, BaseNamesDropOneSuffixInAnyCase) {
    EXPECT_EQ(partBaseName("Barrel_LOW"), "barrel");
    EXPECT_EQ(partBaseName("barrel_high"), "barrel");
    EXPECT_EQ(partBaseName("Grip_Lo"), "grip");
    EXPECT_EQ(partBaseName("grip_hi"), "grip");
    EXPECT_EQ(partBaseName("scope"), "scope");
    EXPECT_EQ(partBaseName("scope_low_high"), "scope_low"); // one suffix only
    EXPECT_EQ(partBaseName("_low"), "_low");                // a suffix alone is a name
    EXPECT_EQ(partBaseName("shallow"), "shallow");          // "low" without the underscore
}

TEST(BakeGroups, PartsPairByBaseName) {
    TwoParts p;
    std::vector<std::string> warnings;
    Result<std::vector<BakeGroup>> groups = matchPartsByName(
        p.low, p.high, "low.obj", "high.obj", [&](const std::string& w) { warnings.push_back(w); });
    ASSERT_TRUE(groups.ok());
    ASSERT_EQ(groups->size(), 2u);
    EXPECT_EQ((*groups)[0].name, "crate");
    EXPECT_EQ((*groups)[1].name, "lid");
    EXPECT_EQ((*groups)[0].highTriangles.size(), p.highA.triangleCount());
    EXPECT_EQ((*groups)[1].highTriangles.size(), p.highB.triangleCount());
    size_t lowA = 0;
    for (uint8_t f : (*groups)[0].lowTriangles) lowA += f;
    EXPECT_EQ(lowA, p.lowA.triangleCount());
    EXPECT_TRUE(warnings.empty());
}

TEST(BakeGroups, UnmatchedLowPartsAreNamedAndNoPairIsAnError) {
    TwoParts p;
    p.high.partNames = {"crate_high", "handle_high"};
    std::vector<std::string> warnings;
    const auto warn = [&](const std::string& w) { warnings.push_back(w); };
    Result<std::vector<BakeGroup>> groups =
        matchPartsByName(p.low, p.high, "low.obj", "high.obj", warn);
    ASSERT_TRUE(groups.ok());
    EXPECT_EQ(groups->size(), 1u);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("lid"), std::string::npos) << warnings[0];

    p.high.partNames = {"barrel_high", "handle_high"};
    groups = matchPartsByName(p.low, p.high, "low.obj", "high.obj", warn);
    ASSERT_FALSE(groups.ok());
    EXPECT_EQ(groups.error().file, "low.obj");

    Mesh unnamed = p.high;
    unnamed.partNames.clear();
    unnamed.trianglePart.clear();
    groups = matchPartsByName(p.low, unnamed, "low.obj", "high.obj", warn);
    ASSERT_FALSE(groups.ok());
    EXPECT_EQ(groups.error().file, "high.obj");
}

TEST(BakeGroups, MatchedPartsEqualEachPartBakedAlone) {
    TwoParts p;
    Result<std::vector<BakeGroup>> groups = matchPartsByName(p.low, p.high, "low", "high", {});
    ASSERT_TRUE(groups.ok());
    const std::vector<RayScene> scenes = scenesOf(p.high, *groups);
    const BakeOutput grouped = bakeGroupedMaps(p.low, p.cage, *groups, scenes, groupOptions());
    const RayScene all = sceneOf(p.high);
    const BakeOutput unmatched = bakeMaps(p.low, p.cage, all, groupOptions());

    // Each part alone: its own low patch (its own tangents and cage) and its own high mesh.
    const Mesh* parts[2][2] = {{&p.lowA, &p.highA}, {&p.lowB, &p.highB}};
    for (const auto& [lowPart, highPart] : parts) {
        const Mesh low = withMikk(*lowPart);
        const RayScene scene = sceneOf(*highPart);
        const BakeOutput alone = bakeMaps(low, extrudedCage(low, 0.1f), scene, groupOptions());
        size_t texels = 0, equal = 0, showsOther = 0;
        for (size_t t = 0; t < alone.coverage.size(); ++t) {
            if (!alone.coverage[t]) continue;
            ++texels;
            equal += grouped.coverage[t] == alone.coverage[t] && sameTexel(grouped, alone, t);
            showsOther += !sameTexel(unmatched, alone, t);
        }
        ASSERT_GT(texels, 1000u);
        EXPECT_EQ(equal, texels);
        // Unmatched, the other part's bumps stand above this one's in many texels.
        EXPECT_GT(showsOther, texels / 5);
    }
    EXPECT_EQ(grouped.stats.coveredTexels, unmatched.stats.coveredTexels);
}

TEST(BakeGroups, HeightMapsShareOneRangeAcrossGroups) {
    TwoParts p;
    Result<std::vector<BakeGroup>> groups = matchPartsByName(p.low, p.high, "low", "high", {});
    ASSERT_TRUE(groups.ok());
    const std::vector<RayScene> scenes = scenesOf(p.high, *groups);
    BakeOptions o = groupOptions();
    o.maps = {BakeMap::kHeight, BakeMap::kDisplacement};
    const BakeOutput out = bakeGroupedMaps(p.low, p.cage, *groups, scenes, o);
    const float lo = out.heightMinMeshUnits, hi = out.heightMaxMeshUnits;
    ASSERT_GT(hi, lo);
    for (size_t t = 0; t < out.coverage.size(); ++t)
        if (out.coverage[t] == 2) {
            EXPECT_NEAR(out.maps[0].data()[t], (out.maps[1].data()[t] - lo) / (hi - lo), 1e-5f);
        }
}

TEST(BakeGroups, ExplicitGroupsBakeAsNameMatchingDoes) {
    TwoParts p;
    const std::vector<BakeGroupSpec> specs = {{"crate", {"Crate_LOW"}, {"crate_high"}, -1, -1, -1},
                                              {"lid", {"lid_lo"}, {"Lid_HI"}, -1, -1, -1}};
    Result<std::vector<BakeGroup>> listed = explicitGroups(p.low, p.high, specs, "low", "high", {});
    Result<std::vector<BakeGroup>> named = matchPartsByName(p.low, p.high, "low", "high", {});
    ASSERT_TRUE(listed.ok() && named.ok());
    const std::vector<RayScene> listedScenes = scenesOf(p.high, *listed);
    const std::vector<RayScene> namedScenes = scenesOf(p.high, *named);
    const BakeOutput a = bakeGroupedMaps(p.low, p.cage, *listed, listedScenes, groupOptions());
    const BakeOutput b = bakeGroupedMaps(p.low, p.cage, *named, namedScenes, groupOptions());
    for (size_t m = 0; m < a.maps.size(); ++m) EXPECT_TRUE(a.maps[m] == b.maps[m]) << m;
}

TEST(BakeGroups, AGroupsOwnDistancesApplyToItsPartOnly) {
    // The lid's group accepts no hit behind its low surface and its own cage is tiny, so the
    // lid's texels whose high surface lies below the low one miss; the crate's are unchanged.
    TwoParts p;
    const std::vector<BakeGroupSpec> plain = {{"crate", {"Crate_LOW"}, {"crate_high"}, -1, -1, -1},
                                              {"lid", {"lid_lo"}, {"Lid_HI"}, -1, -1, -1}};
    std::vector<BakeGroupSpec> own = plain;
    own[1].extrude = 0.001f, own[1].maxFront = 0.2f, own[1].maxBack = 0.0f;
    BakeOptions o = groupOptions();
    o.maps = {BakeMap::kMissMask};
    auto bake = [&](const std::vector<BakeGroupSpec>& specs) {
        Result<std::vector<BakeGroup>> groups =
            explicitGroups(p.low, p.high, specs, "low", "high", {});
        EXPECT_TRUE(groups.ok());
        const std::vector<RayScene> scenes = scenesOf(p.high, *groups);
        return bakeGroupedMaps(p.low, p.cage, *groups, scenes, o);
    };
    const BakeOutput before = bake(plain), after = bake(own);
    EXPECT_GT(after.stats.misses, before.stats.misses + 100);
    // The crate's half of the atlas (u < 0.5) is unchanged.
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 32; ++x)
            EXPECT_EQ(after.maps[0].at(x, y, 0), before.maps[0].at(x, y, 0)) << x << "," << y;
}

TEST(BakeGroups, ExplicitGroupsNamingMissingPartsAreErrors) {
    TwoParts p;
    std::vector<std::string> warnings;
    const auto warn = [&](const std::string& w) { warnings.push_back(w); };
    Result<std::vector<BakeGroup>> g =
        explicitGroups(p.low, p.high, {{"crate", {"Crate_LOW"}, {"crate_hi"}, -1, -1, -1}},
                       "low.obj", "high.obj", warn);
    ASSERT_FALSE(g.ok());
    EXPECT_EQ(g.error().file, "high.obj");
    EXPECT_NE(g.error().problem.find("'crate_hi'"), std::string::npos) << g.error().problem;
    g = explicitGroups(p.low, p.high,
                       {{"a", {"Crate_LOW"}, {"crate_high"}, -1, -1, -1},
                        {"b", {"Crate_LOW"}, {"Lid_HI"}, -1, -1, -1}},
                       "low.obj", "high.obj", warn);
    ASSERT_FALSE(g.ok());
    EXPECT_NE(g.error().problem.find("in two bake groups"), std::string::npos);
    // A low part in no group is named in a warning.
    g = explicitGroups(p.low, p.high, {{"crate", {"Crate_LOW"}, {"crate_high"}, -1, -1, -1}},
                       "low.obj", "high.obj", warn);
    ASSERT_TRUE(g.ok());
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("lid_lo"), std::string::npos) << warnings[0];
}

} // namespace
TEST(BakeGroups, SharedRangesBakeTheBytesOfScenesOfTheirOwn) {
    // Each group's scene is a range of one shared high; it must give every bit of a scene
    // built from a mesh of the group's triangles alone (how groups were baked before), in
    // both BVH layouts and with back faces ignored.
    TwoParts p;
    Result<std::vector<BakeGroup>> groups = matchPartsByName(p.low, p.high, "low", "high", {});
    ASSERT_TRUE(groups.ok());
    BakeOptions o = groupOptions();
    o.maps = {BakeMap::kNormal, BakeMap::kHeight, BakeMap::kObjectNormal,
              BakeMap::kAmbientOcclusion};
    o.aoRays = 8;
    for (const SceneLayout layout : {SceneLayout::kFast, SceneLayout::kCompact})
        for (const bool backfaces : {false, true}) {
            SCOPED_TRACE(::testing::Message() << "compact " << (layout == SceneLayout::kCompact)
                                              << ", ignore back faces " << backfaces);
            RaySceneOptions sceneOptions;
            sceneOptions.layout = layout;
            sceneOptions.ignoreBackfaces = backfaces;
            const std::vector<RayScene> shared = scenesOf(p.high, *groups, sceneOptions);
            std::vector<RayScene> own;
            for (const BakeGroup& g : *groups) {
                Result<RayScene> s =
                    RayScene::build(ownMesh(p.high, g.highTriangles), "high", sceneOptions);
                ASSERT_TRUE(s.ok());
                own.push_back(std::move(*s));
            }
            ASSERT_EQ(shared.size(), own.size());
            for (size_t g = 0; g < own.size(); ++g) {
                EXPECT_EQ(shared[g].indexRows().size(), own[g].indexRows().size());
                EXPECT_EQ(shared[g].bounds().min, own[g].bounds().min);
                EXPECT_EQ(shared[g].bounds().max, own[g].bounds().max);
            }
            const BakeOutput a = bakeGroupedMaps(p.low, p.cage, *groups, shared, o);
            const BakeOutput b = bakeGroupedMaps(p.low, p.cage, *groups, own, o);
            EXPECT_EQ(a.coverage, b.coverage);
            ASSERT_EQ(a.maps.size(), b.maps.size());
            for (size_t m = 0; m < a.maps.size(); ++m)
                EXPECT_EQ(std::memcmp(a.maps[m].data(), b.maps[m].data(),
                                      a.maps[m].pixelCount() * size_t(a.maps[m].channels()) *
                                          sizeof(float)),
                          0)
                    << "map " << m;
            EXPECT_EQ(a.stats.hits, b.stats.hits);
            EXPECT_EQ(a.heightMinMeshUnits, b.heightMinMeshUnits);
            EXPECT_EQ(a.heightMaxMeshUnits, b.heightMaxMeshUnits);
        }
    // The reach measured over a range is the reach of the group's own mesh.
    const std::vector<RayScene> shared = scenesOf(p.high, *groups);
    for (size_t g = 0; g < groups->size(); ++g) {
        const Mesh own = ownMesh(p.high, (*groups)[g].highTriangles);
        const CageDistances a = measureCageDistances(p.low, (*groups)[g].lowTriangles,
                                                     shared[g].mesh(), shared[g].indexRows());
        const CageDistances b = measureCageDistances(p.low, (*groups)[g].lowTriangles, own);
        EXPECT_EQ(a.frontMeshUnits, b.frontMeshUnits);
        EXPECT_EQ(a.backMeshUnits, b.backMeshUnits);
        EXPECT_GT(a.samples, 0u);
    }
}

} // namespace meso
