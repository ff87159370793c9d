// Bakes that are right with no distance given: the reach measured from the meshes catches a
// bump of known depth, a bevelled box bakes with no misses and its rays are straight inside the
// faces and shared at the hard edges, floating detail lands where it floats, the two sides of a
// thin slab and two interpenetrating parts keep to their own surfaces, a skew mask of 0 / 1 is
// the averaged / straight bake, and misses name where they are and what reach would catch them.
#include "support/test_support.h"

#include <meso/jobs/bake_job.h>
#include <meso/jobs/option_names.h>
#include "support/bake_test_meshes.h"
#include <meso/io/image/image_io.h>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <functional>

namespace meso::test {
namespace {

// OBJ with positions, UVs, normals and optional parts ("o" per run of one part's triangles).
void writeObj(const std::string& path, const Mesh& mesh,
              const std::vector<std::string>& partOfTriangle = {}) {
    std::ofstream out(path);
    out.precision(9);
    for (const glm::vec3& p : mesh.positions)
        out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const glm::vec2& t : mesh.uvSets[0]) out << "vt " << t.x << ' ' << t.y << '\n';
    for (const glm::vec3& n : mesh.normals) out << "vn " << n.x << ' ' << n.y << ' ' << n.z << '\n';
    std::string part;
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        if (!partOfTriangle.empty() && partOfTriangle[t] != part)
            out << "o " << (part = partOfTriangle[t]) << '\n';
        out << 'f';
        for (int k = 0; k < 3; ++k) {
            const uint32_t i = mesh.indices[3 * t + size_t(k)] + 1;
            out << ' ' << i << '/' << i << '/' << i;
        }
        out << '\n';
    }
}

Mesh transformed(Mesh mesh, const std::function<glm::vec3(glm::vec3)>& move) {
    for (glm::vec3& p : mesh.positions) p = move(p);
    return mesh;
}

// Appends b's triangles to a (positions, UVs, normals).
Mesh joined(Mesh a, const Mesh& b) {
    const uint32_t base = uint32_t(a.positions.size());
    a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
    a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
    a.uvSets[0].insert(a.uvSets[0].end(), b.uvSets[0].begin(), b.uvSets[0].end());
    for (uint32_t i : b.indices) a.indices.push_back(base + i);
    return a;
}

const float kPi = 3.14159265f;

float degreesBetween(glm::vec3 a, glm::vec3 b) {
    return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)) *
           180.0f / kPi;
}

// The baked images by map name, and the warnings.
struct Baked {
    BakeJobResult result;
    std::vector<std::string> warnings;
    const Image& map(BakeMap m) const {
        for (const BakedImage& b : result.images)
            if (b.map == m) return b.image;
        static const Image none;
        return none;
    }
};

Baked bakeInMemory(BakeJob job) {
    Baked baked;
    RunBakeOptions run;
    run.writeFiles = false;
    run.keepImages = true;
    run.warning = [&](const std::string& w) { baked.warnings.push_back(w); };
    Result<BakeJobResult> r = runBakeJob(job, run);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
    if (r.ok()) baked.result = std::move(*r);
    return baked;
}

// A 2 × 2 plane (z = 0, normal +z) of n × n quads.
Mesh plane(int n, const std::function<float(float, float)>& height = nullptr) {
    const auto h = height ? height : [](float, float) { return 0.0f; };
    Mesh m = makeHeightGrid(n, -1, -1, 1, 1, h, [&](float x, float y) {
        const float e = 1e-3f;
        return glm::vec2(h(x + e, y) - h(x - e, y), h(x, y + e) - h(x, y - e)) / (2 * e);
    });
    return m;
}

TEST(BakeDefaults, APlaneWithABumpOfKnownDepthIsCaughtWithoutDistances) {
    const ScratchDir dir("bake_defaults_bump");
    // A bump 0.3 high and a dimple 0.2 deep: 10 and 7 times the old default reach (1% of the
    // diagonal, 0.028).
    const auto height = [](float x, float y) {
        return 0.3f * std::exp(-((x - 0.4f) * (x - 0.4f) + y * y) / 0.04f) -
               0.2f * std::exp(-((x + 0.4f) * (x + 0.4f) + y * y) / 0.04f);
    };
    writeObj(dir / "low.obj", plane(2));
    writeObj(dir / "high.obj", plane(160, height));
    BakeJob job;
    job.low = dir / "low.obj", job.high = dir / "high.obj", job.output = dir / "n.exr";
    job.size = 64;
    job.maps = {BakeMap::kNormal, BakeMap::kDisplacement};
    const Baked baked = bakeInMemory(job);
    EXPECT_EQ(baked.result.stats.misses, 0u);
    ASSERT_EQ(baked.result.reach.size(), 1u);
    const BakeReach& reach = baked.result.reach[0];
    EXPECT_TRUE(reach.measured);
    EXPECT_GE(reach.frontMeshUnits, 0.3f);
    EXPECT_LT(reach.frontMeshUnits, 0.47f);
    EXPECT_GE(reach.backMeshUnits, 0.2f);
    EXPECT_LT(reach.backMeshUnits, 0.32f);
    EXPECT_NEAR(baked.result.heightMaxMeshUnits, 0.3f, 0.01f);
    EXPECT_NEAR(baked.result.heightMinMeshUnits, -0.2f, 0.01f);
    EXPECT_TRUE(baked.warnings.empty());
    // The JSON names the reach it chose.
    EXPECT_TRUE(baked.result.summary["reach"][0]["measured"].get<bool>());
    EXPECT_FLOAT_EQ(baked.result.summary["reach"][0]["front"].get<float>(), reach.frontMeshUnits);

    // The old default reach misses the bump and the dimple, and says what would catch them.
    job.extrude = 0.028f;
    const Baked shortReach = bakeInMemory(job);
    EXPECT_GT(shortReach.result.stats.misses, 0u);
    ASSERT_EQ(shortReach.warnings.size(), 1u);
    const std::string& w = shortReach.warnings[0];
    EXPECT_NE(w.find("the UV island at u 0.00..1.00, v 0.00..1.00 (100% of the misses)"),
              std::string::npos)
        << w;
    const nlohmann::json& report = shortReach.result.summary["miss_report"];
    EXPECT_EQ(report["misses"].get<uint64_t>(), shortReach.result.stats.misses);
    // Cast on, the missed rays find the bump's top within 0.3 and the dimple's bottom within
    // 0.2 along the normal.
    EXPECT_GE(report["catching_front"].get<float>(), 0.25f);
    EXPECT_LT(report["catching_front"].get<float>(), 0.33f);
    EXPECT_GE(report["catching_back"].get<float>(), 0.15f);
    EXPECT_LT(report["catching_back"].get<float>(), 0.22f);
    EXPECT_NE(w.find(fmt::format("--max-front {:.4g}", report["catching_front"].get<float>())),
              std::string::npos)
        << w;
    // And that reach indeed catches them.
    job.extrude = -1;
    job.maxFront = report["catching_front"].get<float>();
    job.maxBack = report["catching_back"].get<float>();
    EXPECT_EQ(bakeInMemory(job).result.stats.misses, 0u);
}

// The texel's point on the box of makeBox(n, 1): face and position, from its UV; false outside
// every island.
bool boxPointOfUv(glm::vec2 uv, int& face, glm::vec3& point) {
    const int column = int(uv.x * 3), row = int(uv.y * 2);
    if (column < 0 || column > 2 || row < 0 || row > 1) return false;
    face = row * 3 + column;
    const glm::vec2 local = (uv - glm::vec2(float(column) / 3, float(row) / 2) - 0.02f) /
                            glm::vec2(1.0f / 3 - 0.04f, 0.5f - 0.04f);
    if (local.x < 0 || local.x > 1 || local.y < 0 || local.y > 1) return false;
    const int axis = face / 2;
    const float sign = face % 2 ? -1.0f : 1.0f;
    glm::vec3 normal(0.0f), u(0.0f);
    normal[axis] = sign;
    u[(axis + 1) % 3] = 1;
    const glm::vec3 v = glm::cross(normal, u);
    point = normal + (2 * local.x - 1) * u + (2 * local.y - 1) * v;
    return true;
}

TEST(BakeDefaults, ABevelledBoxBakesWithoutMissesStraightInsideAndSharedAtTheEdges) {
    const ScratchDir dir("bake_defaults_box");
    writeObj(dir / "low.obj", makeBox(2, 1.0f));
    writeObj(dir / "high.obj", makeBox(48, 1.0f, 0.1f));
    BakeJob job;
    job.low = dir / "low.obj", job.high = dir / "high.obj", job.output = dir / "n.exr";
    job.size = 192;
    job.maps = {BakeMap::kNormal, BakeMap::kObjectNormal};
    const Baked baked = bakeInMemory(job);
    EXPECT_EQ(baked.result.stats.misses, 0u) << (baked.warnings.empty() ? "" : baked.warnings[0]);
    const Image& tangent = baked.map(BakeMap::kNormal);
    const Image& object = baked.map(BakeMap::kObjectNormal);
    ASSERT_FALSE(tangent.empty());
    int interior = 0, edge = 0;
    float worstInterior = 0, worstEdge = 0;
    for (int y = 0; y < job.size; ++y)
        for (int x = 0; x < job.size; ++x) {
            int face;
            glm::vec3 p;
            const glm::vec2 uv((float(x) + 0.5f) / float(job.size),
                               1 - (float(y) + 0.5f) / float(job.size));
            if (!boxPointOfUv(uv, face, p)) continue;
            const glm::vec3 a = glm::abs(p);
            // Face coordinates of the two in-plane axes: how far from the face's edges.
            const int axis = face / 2;
            const float e1 = 1 - a[(axis + 1) % 3], e2 = 1 - a[(axis + 2) % 3];
            const float* t = tangent.pixel(x, y);
            const float* o = object.pixel(x, y);
            const glm::vec3 n = glm::vec3(o[0], o[1], o[2]) * 2.0f - 1.0f;
            if (std::min(e1, e2) > 0.3f) {
                // Inside the face, past the bevel and the blend: flat and straight.
                worstInterior = std::max(
                    worstInterior,
                    degreesBetween(glm::vec3(t[0], t[1], t[2]) * 2.0f - 1.0f, glm::vec3(0, 0, 1)));
                ++interior;
            } else if (std::min(e1, e2) < 0.03f && std::max(e1, e2) > 0.5f) {
                // At a hard edge, away from the corners: both faces' rays leave the edge along
                // the averaged normal and meet the bevel in its middle, whose normal bisects
                // the two faces.
                glm::vec3 bisector(0.0f);
                bisector[axis] = p[axis] > 0 ? 1.0f : -1.0f;
                const int other = e1 < e2 ? (axis + 1) % 3 : (axis + 2) % 3;
                bisector[other] = p[other] > 0 ? 1.0f : -1.0f;
                worstEdge = std::max(worstEdge, degreesBetween(n, bisector));
                ++edge;
            }
        }
    EXPECT_GT(interior, 1000);
    EXPECT_GT(edge, 100);
    EXPECT_LT(worstInterior, 0.5f);
    EXPECT_LT(worstEdge, 8.0f);
}

// A 2 × 2 × 2 box low and a high of the box with a 0.3 wide square floating 0.15 above the top
// face's point (0.4, 0.4): where does the square land in the top face's island?
glm::vec2 floaterCentre(const std::string& rays) {
    const ScratchDir dir("bake_defaults_floater_" + rays);
    writeObj(dir / "low.obj", makeBox(2, 1.0f));
    Mesh square = transformed(plane(2), [](glm::vec3 p) {
        return glm::vec3(0.4f + 0.15f * p.x, 0.4f + 0.15f * p.y, 1.15f);
    });
    writeObj(dir / "high.obj", joined(makeBox(8, 1.0f), square));
    BakeJob job;
    job.low = dir / "low.obj", job.high = dir / "high.obj", job.output = dir / "h.exr";
    job.size = 192;
    job.maps = {BakeMap::kDisplacement};
    job.rays = *valueNamed(rayModeNames(), rays);
    const Baked baked = bakeInMemory(job);
    // Straight rays leave the wedge at each hard edge unreached: some miss there.
    if (rays != "straight") {
        EXPECT_EQ(baked.result.stats.misses, 0u)
            << rays << ": " << (baked.warnings.empty() ? "" : baked.warnings[0]);
    }
    const Image& h = baked.map(BakeMap::kDisplacement);
    glm::vec2 sum(0.0f);
    int count = 0;
    // The top face (+z) is face 4.
    for (int y = 0; y < job.size; ++y)
        for (int x = 0; x < job.size; ++x) {
            int face;
            glm::vec3 p;
            const glm::vec2 uv((float(x) + 0.5f) / float(job.size),
                               1 - (float(y) + 0.5f) / float(job.size));
            if (!boxPointOfUv(uv, face, p) || face != 4 || h.at(x, y, 0) < 0.1f) continue;
            sum += glm::vec2(p.x, p.y), ++count;
        }
    EXPECT_GT(count, 20) << rays;
    return count ? sum / float(count) : glm::vec2(0.0f);
}

TEST(BakeDefaults, FloatingDetailLandsBelowItselfWithAutoAndStraightRays) {
    // Averaged rays lean toward the corners across the whole face: the square lands shifted
    // toward the face's centre (rays from nearer the centre reach it). Straight and auto rays
    // land it where it floats.
    const glm::vec2 averaged = floaterCentre("averaged");
    const glm::vec2 straight = floaterCentre("straight");
    const glm::vec2 automatic = floaterCentre("auto");
    EXPECT_LT(glm::length(straight - glm::vec2(0.4f)), 0.015f);
    EXPECT_LT(glm::length(automatic - glm::vec2(0.4f)), 0.015f);
    EXPECT_GT(glm::length(averaged - glm::vec2(0.4f)), 0.03f);
}

TEST(BakeDefaults, TheTwoSidesOfAThinSlabBakeTheirOwnSide) {
    const ScratchDir dir("bake_defaults_slab");
    // A 2 × 2 × 0.04 slab; the high's top face carries waves along x, its bottom along y.
    const auto slab = [](int n, bool waves) {
        return transformed(makeBox(n, 1.0f), [waves](glm::vec3 p) {
            glm::vec3 q(p.x, p.y, 0.02f * p.z);
            if (waves && p.z > 0.99f) q.z += 0.008f * std::sin(6 * kPi * p.x);
            if (waves && p.z < -0.99f) q.z += 0.008f * std::sin(6 * kPi * p.y);
            return q;
        });
    };
    Mesh low = slab(2, false), high = slab(96, true);
    high.normals.clear(); // the waves' own normals (area-weighted) come from the mesh
    writeObj(dir / "low.obj", low);
    {
        // Without normals: write positions, UVs and faces only.
        std::ofstream out(dir / "high.obj");
        out.precision(9);
        for (const glm::vec3& p : high.positions)
            out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
        for (size_t t = 0; t < high.triangleCount(); ++t)
            out << "f " << high.indices[3 * t] + 1 << ' ' << high.indices[3 * t + 1] + 1 << ' '
                << high.indices[3 * t + 2] + 1 << '\n';
    }
    BakeJob job;
    job.low = dir / "low.obj", job.high = dir / "high.obj", job.output = dir / "n.exr";
    job.size = 192;
    job.maps = {BakeMap::kObjectNormal};
    const Baked baked = bakeInMemory(job);
    EXPECT_EQ(baked.result.stats.misses, 0u);
    // The reach stays below the slab's thickness.
    EXPECT_LT(baked.result.reach[0].backMeshUnits, 0.04f);
    const Image& n = baked.map(BakeMap::kObjectNormal);
    int top = 0, bottom = 0;
    float topAcross = 0, bottomAcross = 0, topAlong = 0, bottomAlong = 0;
    for (int y = 0; y < job.size; ++y)
        for (int x = 0; x < job.size; ++x) {
            int face;
            glm::vec3 p;
            const glm::vec2 uv((float(x) + 0.5f) / float(job.size),
                               1 - (float(y) + 0.5f) / float(job.size));
            if (!boxPointOfUv(uv, face, p) || face < 4) continue;
            if (std::max(std::abs(p.x), std::abs(p.y)) > 0.9f) continue; // off the rims
            const float* v = n.pixel(x, y);
            const glm::vec3 normal = glm::vec3(v[0], v[1], v[2]) * 2.0f - 1.0f;
            // Top (face 4): tilts in x only; bottom (face 5): in y only.
            if (face == 4) {
                topAlong = std::max(topAlong, std::abs(normal.x));
                topAcross = std::max(topAcross, std::abs(normal.y));
                ++top;
            } else {
                bottomAlong = std::max(bottomAlong, std::abs(normal.y));
                bottomAcross = std::max(bottomAcross, std::abs(normal.x));
                ++bottom;
            }
        }
    EXPECT_GT(top, 1000);
    EXPECT_GT(bottom, 1000);
    // The waves' slope 0.008 · 6π = 0.15: each side shows its own, none of the other's.
    EXPECT_GT(topAlong, 0.1f);
    EXPECT_GT(bottomAlong, 0.1f);
    EXPECT_LT(topAcross, 0.01f);
    EXPECT_LT(bottomAcross, 0.01f);
}

TEST(BakeDefaults, InterpenetratingPartsMatchedByNameKeepToTheirOwnHighParts) {
    const ScratchDir dir("bake_defaults_parts");
    // Two boxes pushed into each other by a quarter of their size; each high box is its low
    // box with a rounded rim. The part-id map must show only the texel's own part.
    const auto shift = [](float dx) {
        return [dx](glm::vec3 p) { return glm::vec3(p.x * 0.5f + dx, p.y * 0.5f, p.z * 0.5f); };
    };
    Mesh lowA = transformed(makeBox(2, 1.0f), shift(-0.375f));
    Mesh lowB = transformed(makeBox(2, 1.0f), shift(0.375f));
    // Part a in the lower half of the atlas, part b in the upper.
    for (glm::vec2& uv : lowA.uvSets[0]) uv.y *= 0.5f;
    for (glm::vec2& uv : lowB.uvSets[0]) uv.y = 0.5f + 0.5f * uv.y;
    Mesh highA = transformed(makeBox(32, 1.0f, 0.08f), shift(-0.375f));
    Mesh highB = transformed(makeBox(32, 1.0f, 0.08f), shift(0.375f));
    std::vector<std::string> lowParts(lowA.triangleCount(), "a_low"),
        highParts(highA.triangleCount(), "a_high");
    lowParts.resize(2 * lowA.triangleCount(), "b_low");
    highParts.resize(2 * highA.triangleCount(), "b_high");
    writeObj(dir / "low.obj", joined(lowA, lowB), lowParts);
    writeObj(dir / "high.obj", joined(highA, highB), highParts);
    BakeJob job;
    job.low = dir / "low.obj", job.high = dir / "high.obj", job.output = dir / "n.exr";
    job.size = 128;
    job.maps = {BakeMap::kPartId, BakeMap::kNormal};
    job.match = BakeMatch::kName;
    job.padding = 0;
    const Baked baked = bakeInMemory(job);
    EXPECT_EQ(baked.result.stats.misses, 0u);
    ASSERT_EQ(baked.result.reach.size(), 2u);
    EXPECT_EQ(baked.result.reach[0].group, "a");
    EXPECT_TRUE(baked.result.reach[0].measured);
    const Image& ids = baked.map(BakeMap::kPartId);
    ASSERT_FALSE(ids.empty());
    // The colour of each half of the atlas: every covered texel of a half must have it.
    glm::vec3 colour[2] = {glm::vec3(-1), glm::vec3(-1)};
    int crossTalk = 0, covered = 0;
    for (int y = 0; y < job.size; ++y)
        for (int x = 0; x < job.size; ++x) {
            const float* c = ids.pixel(x, y);
            const glm::vec3 v(c[0], c[1], c[2]);
            if (v == glm::vec3(0.0f)) continue;        // outside the islands (no padding applies)
            const int half = y < job.size / 2 ? 1 : 0; // rows go down; part b's v is above
            if (colour[half] == glm::vec3(-1)) colour[half] = v;
            crossTalk += v != colour[half];
            ++covered;
        }
    EXPECT_GT(covered, 2000);
    EXPECT_NE(colour[0], colour[1]);
    EXPECT_EQ(crossTalk, 0);
}

// A greyscale mask image of one value.
std::string writeMask(const ScratchDir& dir, const std::string& name, float value) {
    Image mask(16, 16, 1);
    for (float& v : mask.values()) v = value;
    EXPECT_TRUE(writeImage(dir / name, mask, {}).ok());
    return dir / name;
}

TEST(BakeDefaults, ASkewMaskOfZeroIsTheAveragedBakeAndOfOneTheStraightBake) {
    const ScratchDir dir("bake_defaults_mask");
    writeObj(dir / "low.obj", makeBox(2, 1.0f));
    writeObj(dir / "high.obj", makeBox(32, 1.0f, 0.1f));
    BakeJob job;
    job.low = dir / "low.obj", job.high = dir / "high.obj", job.output = dir / "n.exr";
    job.size = 64;
    job.maps = {BakeMap::kNormal, BakeMap::kDisplacement};
    job.maxFront = 0.05f, job.maxBack = 0.1f;
    const auto normalOf = [&](const std::string& rays, const std::string& mask) {
        BakeJob j = job;
        j.rays = *valueNamed(rayModeNames(), rays), j.skewMask = mask;
        const Baked b = bakeInMemory(j);
        return std::vector<float>(b.map(BakeMap::kNormal).values().begin(),
                                  b.map(BakeMap::kNormal).values().end());
    };
    const std::vector<float> averaged = normalOf("averaged", "");
    const std::vector<float> straight = normalOf("straight", "");
    EXPECT_NE(averaged, straight);
    EXPECT_EQ(normalOf("auto", writeMask(dir, "zero.png", 0.0f)), averaged);
    EXPECT_EQ(normalOf("auto", writeMask(dir, "one.png", 1.0f)), straight);
}

} // namespace
} // namespace meso::test
