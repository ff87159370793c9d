// The maps beyond normals and heights against analytic answers: curvature of a sphere, thickness
// of a slab and a ball, ambient occlusion and bent normals of an open plane, a V-groove and a
// hemispherical cavity, positions, ids that never blend, vertex colours and a checker texture
// carried from the high mesh's UVs into the low mesh's.
#include <meso/bake/baker.h>

#include "support/bake_test_meshes.h"
#include <meso_support/mesh/procedural.h>
#include <meso/tangent/tangent_space.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <support/test_materials.h>

namespace meso {
namespace {

Mesh withMikkTangents(const Mesh& mesh) {
    Result<Mesh> m = withTangents(mesh, TangentMethod::kMikkTSpace);
    EXPECT_TRUE(m.ok());
    return m.ok() ? std::move(*m) : mesh;
}

Mesh flatGrid(int n, float x0, float y0, float x1, float y1, float z) {
    return test::makeHeightGrid(
        n, x0, y0, x1, y1, [z](float, float) { return z; },
        [](float, float) { return glm::vec2(0.0f); });
}

// Appends `b` to `a` (same attributes), with its triangles in part `part`.
void append(Mesh& a, const Mesh& b) {
    const uint32_t base = uint32_t(a.positions.size());
    a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
    a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
    a.uvSets[0].insert(a.uvSets[0].end(), b.uvSets[0].begin(), b.uvSets[0].end());
    for (uint32_t i : b.indices) a.indices.push_back(base + i);
}

// A large quad at height z facing `up` (+Z) or down.
Mesh sheet(float z, bool up) {
    Mesh m = flatGrid(1, -50, -50, 50, 50, z);
    if (!up) {
        for (size_t c = 0; c < m.indices.size(); c += 3)
            std::swap(m.indices[c + 1], m.indices[c + 2]);
        for (glm::vec3& n : m.normals) n = -n;
    }
    return m;
}

struct Bake {
    BakeOutput out;
    Mesh low;
};

// Bakes `maps` of `high` onto the unit-square plane z = 0 (cage 0.1 above, hits to 0.1 below).
Bake bakeOntoPlane(const Mesh& high, std::vector<BakeMap> maps, int size, BakeOptions options = {},
                   const HighAttributes* attributes = nullptr) {
    Bake b;
    b.low = withMikkTangents(flatGrid(1, 0, 0, 1, 1, 0));
    Result<RayScene> scene = RayScene::build(high, "high");
    EXPECT_TRUE(scene.ok());
    options.width = options.height = size;
    options.maps = std::move(maps);
    options.maxBackMeshUnits = 0.1f;
    options.attributes = attributes;
    b.out = bakeMaps(b.low, extrudedCage(b.low, 0.1f), *scene, options);
    return b;
}

// Bakes `options` of `high` onto `low` (tangents added) through a cage `cage` mesh units out.
BakeOutput bakeOnto(const Mesh& high, const Mesh& low, float cage, const BakeOptions& options) {
    const Mesh withFrames = withMikkTangents(low);
    Result<RayScene> scene = RayScene::build(high, "high");
    EXPECT_TRUE(scene.ok());
    return bakeMaps(withFrames, extrudedCage(withFrames, cage), *scene, options);
}

// The mean of map 0 over the texels whose rays hit.
double meanOverHits(const BakeOutput& out) {
    double sum = 0;
    size_t count = 0;
    for (size_t t = 0; t < out.coverage.size(); ++t)
        if (out.coverage[t] == 2) sum += out.maps[0].values()[t], ++count;
    return count ? sum / double(count) : 0.0;
}

float degreesBetween(glm::vec3 a, glm::vec3 b) {
    const float c = std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f);
    return std::acos(c) * 180.0f / std::numbers::pi_v<float>;
}

glm::vec3 decoded(const Image& map, int x, int y) {
    const float* p = map.pixel(x, y);
    return glm::vec3(2 * p[0] - 1, 2 * p[1] - 1, 2 * p[2] - 1);
}

TEST(BakeCurvature, SphereOfRadiusOneGivesOne) {
    // Convex outside, concave for the same sphere turned inside out (normals inward).
    for (bool inward : {false, true}) {
        Mesh high = test::makeUvSphere(256, 128, 1.0f);
        if (inward) {
            for (size_t c = 0; c < high.indices.size(); c += 3)
                std::swap(high.indices[c + 1], high.indices[c + 2]);
            for (glm::vec3& n : high.normals) n = -n;
        }
        const Mesh low = withMikkTangents(test::makeUvSphere(24, 12, 1.0f));
        Result<RayScene> scene = RayScene::build(high, "high");
        ASSERT_TRUE(scene.ok());
        const HighAttributes attributes = makeHighAttributes(high, {}, true);
        BakeOptions options;
        options.width = options.height = 64;
        options.maps = {BakeMap::kCurvature};
        options.curvatureScaleMeshUnits = 0.5f; // H·scale = ±0.5: values 0.75 and 0.25
        options.attributes = &attributes;
        const BakeOutput out = bakeMaps(low, extrudedCage(low, 0.05f), *scene, options);
        std::vector<float> values;
        for (size_t t = 0; t < out.coverage.size(); ++t)
            if (out.coverage[t] == 2) values.push_back(out.maps[0].values()[t]);
        std::sort(values.begin(), values.end());
        ASSERT_GT(values.size(), 1000u);
        const float expected = inward ? 0.25f : 0.75f;
        // The poles' fans hold the few texels off by more.
        EXPECT_NEAR(values[values.size() / 20], expected, 0.01f) << inward;
        EXPECT_NEAR(values[values.size() * 19 / 20], expected, 0.01f) << inward;
    }
}

TEST(BakeThickness, SlabOfWidthWGivesW) {
    Mesh high = sheet(0.0f, true);
    append(high, sheet(-0.3f, false));
    BakeOptions options;
    options.aoRays = 16;
    options.thicknessDistanceMeshUnits = 1.0f;
    const Bake b = bakeOntoPlane(high, {BakeMap::kThickness}, 16, options);
    EXPECT_EQ(b.out.stats.thicknessRays, 16u * 16u * 16u);
    for (float v : b.out.maps[0].values()) EXPECT_NEAR(v, 0.3f, 1e-4f);
}

TEST(BakeThickness, BallOfRadiusRGivesR) {
    // Under cosine weighting the depth 2R·cos²θ averages to R.
    BakeOptions options;
    options.width = options.height = 32;
    options.maps = {BakeMap::kThickness};
    options.aoRays = 64;
    options.thicknessDistanceMeshUnits = 4.0f;
    const BakeOutput out = bakeOnto(test::makeUvSphere(256, 128, 1.0f),
                                    test::makeUvSphere(24, 12, 1.0f), 0.05f, options);
    EXPECT_NEAR(4.0 * meanOverHits(out), 1.0, 0.01);
}

TEST(BakeOcclusion, OpenPlaneIsFullyOpenWithItsNormalAsBentNormal) {
    const Bake b = bakeOntoPlane(flatGrid(4, 0, 0, 1, 1, 0.02f),
                                 {BakeMap::kAmbientOcclusion, BakeMap::kBentNormal}, 16);
    for (float v : b.out.maps[0].values()) EXPECT_EQ(v, 1.0f);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            EXPECT_LT(degreesBetween(decoded(b.out.maps[1], x, y), glm::vec3(0, 0, 1)), 1e-3f);
    // Both maps from one set of rays.
    EXPECT_EQ(b.out.stats.aoRays, 16u * 16u * 16u);
}

TEST(BakeOcclusion, VGrooveBendsTowardsItsAxis) {
    // z = |x − 0.5| (walls at 45°) over the unit square, smooth normals only at the crease.
    Mesh high;
    high.uvSets.resize(1);
    const Mesh left = test::makeHeightGrid(
        16, 0, 0, 0.5f, 1, [](float x, float) { return 0.5f - x; },
        [](float, float) { return glm::vec2(-1, 0); });
    const Mesh right = test::makeHeightGrid(
        16, 0.5f, 0, 1, 1, [](float x, float) { return x - 0.5f; },
        [](float, float) { return glm::vec2(1, 0); });
    append(high, left);
    append(high, right);
    BakeOptions options;
    options.aoRays = 256;
    options.aoDistanceMeshUnits = 10.0f;
    options.maxFrontMeshUnits = 1.0f;
    options.maxBackMeshUnits = 1.0f;
    const int size = 64;
    const Bake b =
        bakeOntoPlane(high, {BakeMap::kAmbientOcclusion, BakeMap::kBentNormal}, size, options);
    // The two texel columns beside the floor line lie on the walls (normals at 45°), mirror
    // images of each other. Open directions are those between the walls, |d.x| < d.z, so a wall
    // point beside the floor sees (1/√2)·(1/√2) = 1/2 of its cosine-weighted hemisphere, and
    // its bent normal ∝ (±∫d.x², 0, ∫d.z²) over that wedge leans 12.47° from the axis
    // (integrated numerically from the definition) instead of its wall's 45°; the two columns'
    // mean is the axis itself.
    double open = 0;
    glm::vec3 leftSum(0.0f), rightSum(0.0f);
    for (int y = 8; y < size - 8; ++y) {
        const glm::vec3 l = decoded(b.out.maps[1], size / 2 - 1, y);
        const glm::vec3 r = decoded(b.out.maps[1], size / 2, y);
        EXPECT_GT(l.x, 0.0f); // the left wall's normal leans to +x, and so does its bent normal
        EXPECT_LT(r.x, 0.0f);
        EXPECT_LT(degreesBetween(l, glm::vec3(0, 0, 1)), 25.0f) << y; // its wall's is 45°
        leftSum += l, rightSum += r;
        open += b.out.maps[0].at(size / 2 - 1, y, 0) + b.out.maps[0].at(size / 2, y, 0);
    }
    // Over the rows (256 rays per texel leave about 3° of noise in each).
    EXPECT_LT(degreesBetween(leftSum + rightSum, glm::vec3(0, 0, 1)), 0.5f);
    EXPECT_NEAR(degreesBetween(leftSum, glm::vec3(0, 0, 1)), 12.47f, 1.0f);
    EXPECT_NEAR(degreesBetween(rightSum, glm::vec3(0, 0, 1)), 12.47f, 1.0f);
    EXPECT_NEAR(open / (2.0 * (size - 16)), 0.5, 0.02);
}

TEST(BakeOcclusion, HemisphericalCavityFloorSeesHalfItsHemisphere) {
    // A bowl of radius 1 open to +Z, rim at z = 0: from the floor's centre the opening spans
    // 45° about the normal, so the cosine-weighted open share is sin²45° = 1/2 (any ao
    // distance beyond √2, the farthest wall seen).
    const Mesh sphere = test::makeUvSphere(256, 128, 1.0f);
    Mesh bowl;
    bowl.uvSets.resize(1);
    std::vector<uint32_t> remap(sphere.positions.size(), ~0u);
    for (size_t c = 0; c < sphere.indices.size(); c += 3) {
        const uint32_t* i = &sphere.indices[c];
        if (sphere.positions[i[0]].y > 1e-6f || sphere.positions[i[1]].y > 1e-6f ||
            sphere.positions[i[2]].y > 1e-6f)
            continue;
        for (int k = 0; k < 3; ++k) {
            if (remap[i[k]] == ~0u) {
                const glm::vec3 p = sphere.positions[i[k]];
                const glm::vec3 mirrored(p.x, p.z, p.y); // y ↔ z: a mirror, so fronts face in
                remap[i[k]] = uint32_t(bowl.positions.size());
                bowl.positions.push_back(mirrored + glm::vec3(0.5f, 0.5f, 0.0f));
                bowl.normals.push_back(-mirrored);
                bowl.uvSets[0].push_back(glm::vec2(0.0f));
            }
            bowl.indices.push_back(remap[i[k]]);
        }
    }
    // A small low patch just above the floor at (0.5, 0.5, −1).
    BakeOptions options;
    options.width = options.height = 8;
    options.maps = {BakeMap::kAmbientOcclusion};
    options.aoRays = 1024;
    options.aoDistanceMeshUnits = 2.0f;
    const BakeOutput out =
        bakeOnto(bowl, flatGrid(1, 0.49f, 0.49f, 0.51f, 0.51f, -0.99f), 0.05f, options);
    ASSERT_EQ(out.stats.misses, 0u);
    ASSERT_EQ(out.stats.coveredTexels, 64u);
    EXPECT_NEAR(meanOverHits(out), 0.5, 0.01);
}

TEST(BakePosition, PlaneGivesItsPositionInTheHighBounds) {
    // The high plane spans [0, 2] × [0, 1] at z = 0.02; the low plane bakes its left half.
    Mesh high = flatGrid(4, 0, 0, 2, 1, 0.02f);
    const int size = 16;
    const Bake b = bakeOntoPlane(high, {BakeMap::kPosition}, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float* p = b.out.maps[0].pixel(x, y);
            EXPECT_NEAR(p[0], 0.5f * (float(x) + 0.5f) / float(size), 1e-5f);
            EXPECT_NEAR(p[1], 1.0f - (float(y) + 0.5f) / float(size), 1e-5f);
            EXPECT_EQ(p[2], 0.0f); // a flat bound: 0
        }
}

TEST(BakeIds, MultiSampleTexelsTakeTheirMostCommonId) {
    // Parts "left" over x < 0.575 and "right" beyond, with materials of the same names. At 8²
    // texels with 3 × 3 samples, texel column 4 (x in [0.5, 0.625]) has two sample columns on
    // the left and one on the right.
    Mesh high = flatGrid(4, 0, 0, 0.575f, 1, 0.02f);
    append(high, flatGrid(4, 0.575f, 0, 1, 1, 0.02f));
    high.partNames = {"left", "right"};
    high.materials = {namedMaterial("left", glm::vec4(1.0f), ""),
                      namedMaterial("right", glm::vec4(1.0f), "")};
    for (size_t t = 0; t < high.triangleCount(); ++t) {
        high.trianglePart.push_back(t < 32 ? 0 : 1);
        high.triangleMaterial.push_back(t < 32 ? 0 : 1);
    }
    const HighAttributes attributes = makeHighAttributes(high, {}, false);
    BakeOptions options;
    options.samplesPerTexel = 9;
    const Bake b =
        bakeOntoPlane(high, {BakeMap::kPartId, BakeMap::kMaterialId}, 8, options, &attributes);
    const glm::vec3 left = idPaletteLinear("left"), right = idPaletteLinear("right");
    ASSERT_NE(left, right);
    for (const Image& map : b.out.maps)
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) {
                const float* p = map.pixel(x, y);
                EXPECT_EQ(glm::vec3(p[0], p[1], p[2]), x <= 4 ? left : right) << x << "," << y;
            }
}

// idPaletteColor("barrel") in 8-bit codes, as first released.
constexpr int kBarrelCodes[3] = {68, 124, 184};

TEST(BakeIds, PaletteIsStableAndExactInEightBits) {
    // Fixed forever: the same name gives the same colour in every bake and every version.
    EXPECT_EQ(glm::round(idPaletteColor("barrel") * 255.0f), idPaletteColor("barrel") * 255.0f);
    EXPECT_NE(idPaletteColor("barrel"), idPaletteColor("grip"));
    // Written through the sRGB curve, the linear form lands on the same codes.
    const glm::vec3 linear = idPaletteLinear("barrel");
    EXPECT_EQ(glm::round(255.0f * glm::vec3(linearToSrgb(linear.x), linearToSrgb(linear.y),
                                            linearToSrgb(linear.z))),
              idPaletteColor("barrel") * 255.0f);
    const glm::vec3 codes = idPaletteColor("barrel") * 255.0f;
    EXPECT_EQ(glm::ivec3(codes), glm::ivec3(kBarrelCodes[0], kBarrelCodes[1], kBarrelCodes[2]));
}

TEST(BakeVertexColor, InterpolatesTheHighMeshColours) {
    Mesh high = flatGrid(4, 0, 0, 1, 1, 0.02f);
    high.colorSets.resize(1);
    for (const glm::vec3& p : high.positions)
        high.colorSets[0].push_back(glm::vec4(p.x, p.y, 0.5f, 1));
    const HighAttributes attributes = makeHighAttributes(high, {}, false); // linear colours
    const int size = 16;
    const Bake b = bakeOntoPlane(high, {BakeMap::kVertexColor}, size, {}, &attributes);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float* p = b.out.maps[0].pixel(x, y);
            EXPECT_NEAR(p[0], (float(x) + 0.5f) / float(size), 1e-5f);
            EXPECT_NEAR(p[1], 1.0f - (float(y) + 0.5f) / float(size), 1e-5f);
            EXPECT_NEAR(p[2], 0.5f, 1e-6f);
        }
}

TEST(BakeBaseColor, CheckerMovesFromTheHighUvsIntoTheLowOnes) {
    // The high plane's UVs are its position turned by 90° and doubled (u = 2y, v = 2x): the
    // 4 × 4 checker texture repeats twice across it, transposed.
    Mesh high = flatGrid(4, 0, 0, 1, 1, 0.02f);
    for (size_t v = 0; v < high.positions.size(); ++v)
        high.uvSets[0][v] = 2.0f * glm::vec2(high.positions[v].y, high.positions[v].x);
    high.materials = {namedMaterial("checker", glm::vec4(0.5f, 1.0f, 1.0f, 1.0f), "checker.png")};
    high.triangleMaterial.assign(high.triangleCount(), 0);
    // 16² texels in 4 × 4 cells of 4² texels: bilinear sampling is exact half a texel away
    // from a cell edge.
    Image checker(16, 16, 3);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            for (int c = 0; c < 3; ++c) checker.at(x, y, c) = (x / 4 + y / 4) % 2 ? 0.8f : 0.2f;
    std::vector<MaterialImages> images(1);
    images[0].baseColor = checker;
    const HighAttributes attributes = makeHighAttributes(high, std::move(images), false);
    const int size = 64;
    const Bake b = bakeOntoPlane(high, {BakeMap::kBaseColor}, size, {}, &attributes);
    int checked = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float px = (float(x) + 0.5f) / float(size), py = 1.0f - (float(y) + 0.5f) / size;
            // The hit's texture position in texels (row 0 at the top; u = 2y, v = 2x).
            const float tx = std::fmod(2 * py, 1.0f) * 16, ty = (1 - std::fmod(2 * px, 1.0f)) * 16;
            const float dx = std::abs(tx / 4 - std::round(tx / 4)) * 4;
            const float dy = std::abs(ty / 4 - std::round(ty / 4)) * 4;
            if (dx < 0.6f || dy < 0.6f) continue; // within the bilinear blend of an edge
            const float expected = (int(tx / 4) + int(ty / 4)) % 2 ? 0.8f : 0.2f;
            const float* p = b.out.maps[0].pixel(x, y);
            EXPECT_NEAR(p[0], 0.5f * expected, 1e-5f) << x << "," << y;
            EXPECT_NEAR(p[1], expected, 1e-5f) << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, size * size / 2);
}

// A flat image of one RGBA value.
Image uniformImage(int channels, glm::vec4 value) {
    Image image(4, 4, channels);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            for (int c = 0; c < channels; ++c) image.at(x, y, c) = value[c];
    return image;
}

TEST(BakeMaterialChannels, FactorsTimesTexturesOfEachMaterial) {
    // The left half of the high plane is a textured glTF-like material, the right half one of
    // factors alone.
    Mesh high = flatGrid(4, 0, 0, 1, 1, 0.02f);
    MeshMaterial textured = namedMaterial("textured", glm::vec4(1.0f, 1.0f, 1.0f, 0.5f), "");
    textured.roughnessFactor = 0.8f, textured.metallicFactor = 1.0f;
    textured.metallicRoughnessTexture.path = "mr.png";
    textured.emissiveFactor = glm::vec3(1.0f, 0.5f, 0.25f);
    textured.emissiveTexture.path = "e.png";
    textured.occlusionTexture.path = "o.png";
    textured.occlusionStrength = 0.5f;
    textured.alphaMode = AlphaMode::kBlend;
    MeshMaterial plain = namedMaterial("plain", glm::vec4(0.5f), "");
    plain.roughnessFactor = 0.3f, plain.metallicFactor = 0.0f; // opaque: opacity 1
    high.materials = {textured, plain};
    for (size_t t = 0; t < high.triangleCount(); ++t) {
        const float x =
            (high.positions[high.indices[3 * t]].x + high.positions[high.indices[3 * t + 1]].x +
             high.positions[high.indices[3 * t + 2]].x) /
            3;
        high.triangleMaterial.push_back(x < 0.5f ? 0 : 1);
    }
    std::vector<MaterialImages> images(2);
    images[0].metallicRoughness = uniformImage(3, glm::vec4(0.0f, 0.5f, 0.25f, 1.0f));
    images[0].emissive = uniformImage(3, glm::vec4(0.5f));
    images[0].occlusion = uniformImage(1, glm::vec4(0.6f));
    const HighAttributes attributes = makeHighAttributes(high, std::move(images), false);
    const std::vector<BakeMap> maps = {BakeMap::kRoughness, BakeMap::kMetallic, BakeMap::kEmissive,
                                       BakeMap::kOpacity, BakeMap::kOcclusion};
    const int size = 32;
    const Bake b = bakeOntoPlane(high, maps, size, {}, &attributes);
    int checked = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float u = (float(x) + 0.5f) / float(size);
            if (std::abs(u - 0.5f) < 0.05f) continue; // a texel's samples may straddle the seam
            const bool left = u < 0.5f;
            EXPECT_NEAR(b.out.maps[0].at(x, y, 0), left ? 0.8f * 0.5f : 0.3f, 1e-6f);
            EXPECT_NEAR(b.out.maps[1].at(x, y, 0), left ? 0.25f : 0.0f, 1e-6f);
            const glm::vec3 e(b.out.maps[2].at(x, y, 0), b.out.maps[2].at(x, y, 1),
                              b.out.maps[2].at(x, y, 2));
            EXPECT_LT(glm::length(e - (left ? glm::vec3(0.5f, 0.25f, 0.125f) : glm::vec3(0.0f))),
                      1e-6f);
            EXPECT_NEAR(b.out.maps[3].at(x, y, 0), left ? 0.5f : 1.0f, 1e-6f);
            // 1 + strength · (texture - 1); no texture: 1.
            EXPECT_NEAR(b.out.maps[4].at(x, y, 0), left ? 0.8f : 1.0f, 1e-6f);
            ++checked;
        }
    EXPECT_GT(checked, size * size * 8 / 10);
}

TEST(BakeMaterialChannels, GltfVertexColoursTintTheBaseColour) {
    // glTF's COLOR_0 multiplies the base colour and, for a blended material, its alpha.
    Mesh high = flatGrid(4, 0, 0, 1, 1, 0.02f);
    high.materials = {namedMaterial("tinted", glm::vec4(0.5f, 1.0f, 1.0f, 0.8f), "")};
    high.materials[0].alphaMode = AlphaMode::kBlend;
    high.triangleMaterial.assign(high.triangleCount(), 0);
    high.colorSets = {std::vector<glm::vec4>(high.vertexCount(), glm::vec4(0.5f, 0.25f, 1, 0.5f))};
    for (bool gltf : {false, true}) {
        HighAttributes attributes = makeHighAttributes(high, {}, false);
        attributes.vertexColorsTintBaseColor = gltf;
        const Bake b =
            bakeOntoPlane(high, {BakeMap::kBaseColor, BakeMap::kOpacity}, 8, {}, &attributes);
        const float* p = b.out.maps[0].pixel(4, 4);
        EXPECT_NEAR(p[0], gltf ? 0.25f : 0.5f, 1e-6f);
        EXPECT_NEAR(p[1], gltf ? 0.25f : 1.0f, 1e-6f);
        EXPECT_NEAR(b.out.maps[1].at(4, 4, 0), gltf ? 0.4f : 0.8f, 1e-6f);
    }
}

// The unit normal a texel of an encoded normal texture holds.
glm::vec3 texelNormal(int cellX, int cellY) {
    const float a = 0.35f * float(1 + cellX + 2 * cellY), b = 0.9f * float(cellX - cellY);
    return glm::vec3(std::sin(a) * std::cos(b), std::sin(a) * std::sin(b), std::cos(a));
}

TEST(BakeHighNormalTexture, FlatHighReproducesItsTextureOnAFlatLow) {
    // A 16² normal texture of 2 × 2 cells of different normals on a flat high whose UVs are
    // the low's: the low's tangent-space map is the texture itself.
    Mesh high = flatGrid(4, 0, 0, 1, 1, 0.02f);
    high.materials = {namedMaterial("detail", glm::vec4(1.0f), "")};
    high.materials[0].normalTexture.path = "detail_normal.png";
    high.triangleMaterial.assign(high.triangleCount(), 0);
    std::vector<MaterialImages> images(1);
    images[0].normal = Image(16, 16, 3);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const glm::vec3 n = texelNormal(x / 8, y / 8);
            for (int c = 0; c < 3; ++c) images[0].normal.at(x, y, c) = 0.5f * n[c] + 0.5f;
        }
    const HighAttributes attributes = makeHighAttributes(high, std::move(images), false, true);
    ASSERT_TRUE(attributes.hasNormalTextures());
    const int size = 64;
    const Bake b = bakeOntoPlane(high, {BakeMap::kNormal}, size, {}, &attributes);
    int checked = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            // The texture texel under the low's texel (same UVs; row 0 at the top in both).
            const float tx = (float(x) + 0.5f) / float(size) * 16,
                        ty = (float(y) + 0.5f) / size * 16;
            const auto nearEdge = [](float t) {
                return std::abs(t - 8) < 0.6f || t < 0.6f || t > 15.4f;
            };
            if (nearEdge(tx) || nearEdge(ty)) continue; // in the bilinear blend of two cells
            const glm::vec3 expected = texelNormal(int(tx) / 8, int(ty) / 8);
            EXPECT_LT(degreesBetween(decoded(b.out.maps[0], x, y), expected), 1e-3f)
                << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, size * size / 2);
}

TEST(BakeHighNormalTexture, CurvedHighTiltsEveryNormalAlongItsTangent) {
    // A sphere whose normal texture tilts every normal by `a` towards +u (east): the baked
    // object-space normal is cos a · N + sin a · E with N the sphere's normal and E the unit
    // east direction, Y × N (u grows with the longitude; the poles are +Y and -Y).
    const float a = 0.4f;
    Mesh high = test::makeUvSphere(256, 128, 1.0f);
    high.materials = {namedMaterial("tilt", glm::vec4(1.0f), "")};
    high.materials[0].normalTexture.path = "tilt.png";
    high.triangleMaterial.assign(high.triangleCount(), 0);
    std::vector<MaterialImages> images(1);
    images[0].normal = uniformImage(
        3, glm::vec4(0.5f * std::sin(a) + 0.5f, 0.5f, 0.5f * std::cos(a) + 0.5f, 1.0f));
    const HighAttributes attributes = makeHighAttributes(high, std::move(images), false, true);
    BakeOptions options;
    options.width = options.height = 128;
    options.maps = {BakeMap::kObjectNormal, BakeMap::kPosition};
    options.attributes = &attributes;
    const BakeOutput out = bakeOnto(high, test::makeUvSphere(24, 12, 1.0f), 0.05f, options);
    const Bounds& bounds = attributes.bounds;
    int checked = 0;
    float worst = 0;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) {
            if (out.coverage[size_t(y) * 128 + size_t(x)] != 2) continue;
            const float* q = out.maps[1].pixel(x, y);
            const glm::vec3 hit = bounds.min + glm::vec3(q[0], q[1], q[2]) * bounds.extent();
            const glm::vec3 n = glm::normalize(hit);
            if (std::abs(n.y) > 0.8f) continue; // near the poles east turns quickly
            const glm::vec3 east = glm::normalize(glm::cross(glm::vec3(0, 1, 0), n));
            const glm::vec3 expected = std::cos(a) * n + std::sin(a) * east;
            worst = std::max(worst, degreesBetween(decoded(out.maps[0], x, y), expected));
            ++checked;
        }
    EXPECT_GT(checked, 4000);
    EXPECT_LT(worst, 0.25f);
}

} // namespace
} // namespace meso
