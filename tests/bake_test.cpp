// meso bake end to end: outputs, determinism across --threads, the glTF it writes, and every
// bad input meso reports (message, exit code, nothing written).
#include "support/test_support.h"

#include <meso/jobs/bake_job.h>
#include "support/bake_test_meshes.h"
#include <meso/bake/high_attributes.h>
#include <meso/io/image/image_io.h>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

namespace meso::test {
namespace {

// Writes positions, UVs (if any) and triangles as OBJ.
void writeObj(const std::string& path, const Mesh& mesh) {
    std::ofstream out(path);
    out.precision(9);
    for (const glm::vec3& p : mesh.positions)
        out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    const bool uvs = mesh.hasUvs();
    if (uvs)
        for (const glm::vec2& t : mesh.uvSets[0]) out << "vt " << t.x << ' ' << t.y << '\n';
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        out << 'f';
        for (int k = 0; k < 3; ++k) {
            const uint32_t i = mesh.indices[3 * t + size_t(k)] + 1;
            out << ' ' << i;
            if (uvs) out << '/' << i;
        }
        out << '\n';
    }
}

// A scratch folder with low.obj (coarse UV sphere) and high.obj (dense sphere, 2% larger).
struct Pair {
    ScratchDir dir;
    std::string low, high;
    explicit Pair(const std::string& name)
        : dir(name), low(dir / "low.obj"), high(dir / "high.obj") {
        writeObj(low, makeUvSphere(24, 12, 1.0f));
        Mesh dense = makeUvSphere(96, 48, 1.02f);
        dense.uvSets.clear();
        writeObj(high, dense);
    }
    std::string args(const std::string& extra) const {
        return "bake --high '" + high + "' --low '" + low + "' --extrude 0.1 --size 64 " + extra;
    }
};

TEST(BakeCommand, WritesTheNormalMapAndAJsonSummary) {
    const Pair pair("bake_cmd_basic");
    const CommandResult r = runMeso(pair.args("-o '" + (pair.dir / "n.png") + "' --json -q"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_GT(j["texels"].get<int>(), 64 * 64 / 2);
    EXPECT_EQ(j["rays"].get<int>(), j["texels"].get<int>());
    EXPECT_EQ(j["misses"].get<int>(), 0);
    for (const char* stage : {"load", "bvh", "rays", "pad", "write"})
        EXPECT_TRUE(j["seconds"].contains(stage)) << stage;
    Result<LoadedImage> image = readImage(pair.dir / "n.png");
    ASSERT_TRUE(image.ok());
    EXPECT_EQ(image->image.width(), 64);
    EXPECT_EQ(image->info.bitsPerChannel, 8);
}

TEST(BakeCommand, SeveralMapsGetOneFileEach) {
    const Pair pair("bake_cmd_maps");
    const CommandResult r = runMeso(pair.args("-o '" + (pair.dir / "m.png") +
                                              "' --map normal --map height --map displacement "
                                              "--map misses -q"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(listFiles(pair.dir.path()),
              "high.obj low.obj m_displacement.exr m_height.png m_misses.png m_normal.png");
    Result<LoadedImage> height = readImage(pair.dir / "m_height.png");
    ASSERT_TRUE(height.ok());
    // The high sphere lies 0.02 outside the vertices of the low one, more between them.
    const float lo = std::stof(height->info.metadata["height_min"]);
    const float hi = std::stof(height->info.metadata["height_max"]);
    EXPECT_NEAR(lo, 0.02f, 0.005f);
    EXPECT_GT(hi, lo);
    EXPECT_LT(hi, 0.06f);
    Result<LoadedImage> displacement = readImage(pair.dir / "m_displacement.exr");
    ASSERT_TRUE(displacement.ok());
    EXPECT_TRUE(displacement->info.isFloat);
}

TEST(BakeCommand, AFormatThatCannotHoldAMapIsAUsageErrorBeforeAnyMeshIsRead) {
    const Pair pair("bake_cmd_format_holds");
    // The high mesh does not exist: the refusal comes before any file is read.
    const std::string args =
        "bake --high '" + (pair.dir / "absent.obj") + "' --low '" + pair.low + "' --size 64 -q ";
    const CommandResult bc5 =
        runMeso(args + "-o '" + (pair.dir / "out.dds") + "' --map normal --map ao --format bc5");
    EXPECT_EQ(bc5.exitCode, 2) << bc5.err;
    EXPECT_NE(bc5.err.find("--format bc5 cannot hold the ao map"), std::string::npos) << bc5.err;
    const CommandResult hdr =
        runMeso(args + "-o '" + (pair.dir / "out.hdr") + "' --map normal --map height");
    EXPECT_EQ(hdr.exitCode, 2) << hdr.err;
    EXPECT_NE(hdr.err.find("the height map has 1"), std::string::npos) << hdr.err;
    EXPECT_EQ(listFiles(pair.dir.path()), "high.obj low.obj");
}

TEST(BakeCommand, AnOutputThatFailsLeavesNoFileOfTheBake) {
    const Pair pair("bake_cmd_all_or_nothing");
    // The ao map's name is taken by a folder: the normal map and the glTF, written before it
    // is found, must not be left behind either.
    std::filesystem::create_directory(pair.dir / "m_ao.png");
    const CommandResult r =
        runMeso(pair.args("-o '" + (pair.dir / "m.png") + "' --map normal --map ao --ao-rays 4 " +
                          "--gltf '" + (pair.dir / "m.glb") + "' -q"));
    EXPECT_EQ(r.exitCode, 4) << r.err;
    EXPECT_NE(r.err.find("m_ao.png"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(pair.dir.path()), "high.obj low.obj m_ao.png");
    // Once the name is free the same bake writes all three.
    std::filesystem::remove(pair.dir / "m_ao.png");
    const CommandResult ok =
        runMeso(pair.args("-o '" + (pair.dir / "m.png") + "' --map normal --map ao --ao-rays 4 " +
                          "--gltf '" + (pair.dir / "m.glb") + "' -q"));
    EXPECT_EQ(ok.exitCode, 0) << ok.err;
    EXPECT_EQ(listFiles(pair.dir.path()), "high.obj low.obj m.glb m_ao.png m_normal.png");
}

TEST(BakeCommand, AMeasuredReachIsPrintedPutInTheJsonAndSaved) {
    const Pair pair("bake_cmd_reach");
    // No distance flag: the high sphere lies 0.02 outside the low one's vertices.
    const std::string args = "bake --high '" + pair.high + "' --low '" + pair.low +
                             "' --size 64 -o '" + (pair.dir / "n.png") + "' ";
    const CommandResult r = runMeso(args + "--json --save-job '" + (pair.dir / "job.json") + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json reach = nlohmann::json::parse(r.out)["reach"][0];
    EXPECT_TRUE(reach["measured"].get<bool>());
    const float front = reach["front"].get<float>();
    EXPECT_GT(front, 0.02f);
    EXPECT_LT(front, 0.07f); // 0.02 plus the low's facets, × 1.5 and a margin
    EXPECT_EQ(nlohmann::json::parse(r.out)["misses"].get<int>(), 0);
    std::ifstream saved(pair.dir / "job.json");
    const nlohmann::json job = nlohmann::json::parse(saved);
    EXPECT_FLOAT_EQ(job["max-front"].get<float>(), front);
    EXPECT_FLOAT_EQ(job["max-back"].get<float>(), reach["back"].get<float>());
    const CommandResult text = runMeso(args);
    ASSERT_EQ(text.exitCode, 0) << text.err;
    EXPECT_NE(text.out.find("inside the low surface, mesh units along its normal (measured from "
                            "the meshes); rays auto"),
              std::string::npos)
        << text.out;
}

TEST(BakeCommand, OneAndTwoThreadsWriteTheSameBytes) {
    const Pair pair("bake_cmd_threads");
    const std::string common = " --map normal --map ao --ao-rays 4 --samples 4 -q";
    ASSERT_EQ(runMeso(pair.args("-o '" + (pair.dir / "a.png") + "' --threads 1" + common)).exitCode,
              0);
    ASSERT_EQ(runMeso(pair.args("-o '" + (pair.dir / "b.png") + "' --threads 2" + common)).exitCode,
              0);
    EXPECT_EQ(readBytes(pair.dir / "a_normal.png"), readBytes(pair.dir / "b_normal.png"));
    EXPECT_EQ(readBytes(pair.dir / "a_ao.png"), readBytes(pair.dir / "b_ao.png"));
}

TEST(BakeCommand, GltfPassesTheKhronosValidator) {
    const Pair pair("bake_cmd_gltf");
    const std::string glb = pair.dir / "low.glb";
    ASSERT_EQ(
        runMeso(pair.args("-o '" + (pair.dir / "n.png") + "' --gltf '" + glb + "' -q")).exitCode,
        0);
    const std::string validator = sourcePath("tests/reference/gltf_validate.js");
    const std::string command = "node '" + validator + "' '" + glb + "' > /dev/null 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0);
}

TEST(BakeCommand, GltfMaterialBindsTheBakedOcclusion) {
    const Pair pair("bake_cmd_gltf_material");
    const std::string gltf = pair.dir / "low.gltf";
    ASSERT_EQ(runMeso(pair.args("-o '" + (pair.dir / "n.png") + "' --map normal --map ao " +
                                "--ao-rays 4 --gltf '" + gltf + "' -q"))
                  .exitCode,
              0);
    std::ifstream in(gltf);
    const nlohmann::json json = nlohmann::json::parse(in);
    const nlohmann::json& material = json["materials"][0];
    const auto uri = [&](const char* slot) {
        const int texture = material[slot]["index"].get<int>();
        return json["images"][json["textures"][texture]["source"].get<int>()]["uri"];
    };
    EXPECT_EQ(uri("normalTexture"), "n_normal.png");
    EXPECT_EQ(uri("occlusionTexture"), "n_ao.png");
    const std::string validator = sourcePath("tests/reference/gltf_validate.js");
    const std::string command = "node '" + validator + "' '" + gltf + "' > /dev/null 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0);
}

TEST(BakeCommand, Ktx2MapsAreZstdSupercompressedOnRequest) {
    const Pair pair("bake_cmd_zstd");
    const std::string plain = pair.dir / "plain.ktx2", packed = pair.dir / "packed.ktx2";
    ASSERT_EQ(runMeso(pair.args("-o '" + plain + "' -q")).exitCode, 0);
    ASSERT_EQ(runMeso(pair.args("-o '" + packed + "' --zstd 3 -q")).exitCode, 0);
    const std::string a = readBytes(plain), b = readBytes(packed);
    ASSERT_GT(a.size(), 48u);
    ASSERT_GT(b.size(), 48u);
    EXPECT_EQ(uint8_t(a[44]), 0u); // supercompressionScheme: none
    EXPECT_EQ(uint8_t(b[44]), 2u); // Zstandard
    EXPECT_LT(b.size(), a.size());
    // The same blocks once inflated: both decode to the same texels.
    const Result<LoadedImage> x = readImage(plain), y = readImage(packed);
    ASSERT_TRUE(x.ok() && y.ok());
    EXPECT_EQ(x->image, y->image);
    const CommandResult refused = runMeso(pair.args("-o '" + (pair.dir / "n.png") + "' --zstd 3"));
    EXPECT_EQ(refused.exitCode, 2);
    EXPECT_NE(refused.err.find("--zstd needs a .ktx2 output"), std::string::npos) << refused.err;
}

TEST(BakeCommand, LowMeshWithoutUvsIsRefusedWithAHint) {
    const Pair pair("bake_cmd_nouv");
    Mesh bare = makeUvSphere(8, 4, 1.0f);
    bare.uvSets.clear();
    writeObj(pair.low, bare);
    const CommandResult r = runMeso(pair.args("-o '" + (pair.dir / "n.png") + "'"));
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("error: the low mesh has no UVs"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("unwrap"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(pair.dir.path()), "high.obj low.obj");
}

TEST(BakeCommand, CageWithOtherTopologyIsRefused) {
    const Pair pair("bake_cmd_cage");
    writeObj(pair.dir / "cage.obj", makeUvSphere(20, 10, 1.1f));
    const CommandResult r = runMeso(
        pair.args("-o '" + (pair.dir / "n.png") + "' --cage '" + (pair.dir / "cage.obj") + "'"));
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("topology differs"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(pair.dir.path()), "cage.obj high.obj low.obj");
}

TEST(BakeCommand, ExplicitCageBakesLikeTheExtrudedOne) {
    const Pair pair("bake_cmd_cage_ok");
    Mesh cage = makeUvSphere(24, 12, 1.0f);
    // The low sphere's vertices pushed out by 0.1 along their (radial, smooth) normals.
    for (glm::vec3& p : cage.positions) p *= 1.1f;
    writeObj(pair.dir / "cage.obj", cage);
    ASSERT_EQ(runMeso(pair.args("-o '" + (pair.dir / "a.png") + "' -q --bits 16")).exitCode, 0);
    ASSERT_EQ(runMeso(pair.args("-o '" + (pair.dir / "b.png") + "' -q --bits 16 --cage '" +
                                (pair.dir / "cage.obj") + "'"))
                  .exitCode,
              0);
    Result<LoadedImage> a = readImage(pair.dir / "a.png"), b = readImage(pair.dir / "b.png");
    ASSERT_TRUE(a.ok() && b.ok());
    float worst = 0;
    for (size_t i = 0; i < a->image.values().size(); ++i)
        worst = std::max(worst, std::abs(a->image.data()[i] - b->image.data()[i]));
    EXPECT_LT(worst, 0.02f); // ray directions differ: radial vs face-averaged normals
}

TEST(BakeCommand, EmptyHighMeshIsRefused) {
    const Pair pair("bake_cmd_empty");
    std::ofstream(pair.high) << "v 0 0 0\nv 1 0 0\n";
    const CommandResult r = runMeso(pair.args("-o '" + (pair.dir / "n.png") + "'"));
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("error: "), std::string::npos);
    EXPECT_NE(r.err.find("high.obj"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(pair.dir.path()), "high.obj low.obj");
}

TEST(BakeCommand, NanInTheHighMeshIsRefused) {
    const Pair pair("bake_cmd_nan");
    std::ofstream(pair.high) << "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n";
    const CommandResult r = runMeso(pair.args("-o '" + (pair.dir / "n.png") + "'"));
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("high.obj"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(pair.dir.path()), "high.obj low.obj");
}

TEST(BakeCommand, SizeOver32768IsAUsageError) {
    const Pair pair("bake_cmd_size");
    const CommandResult r = runMeso("bake --high '" + pair.high + "' --low '" + pair.low +
                                    "' --size 40000 -o '" + (pair.dir / "n.png") + "'");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("32768"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(pair.dir.path()), "high.obj low.obj");
}

TEST(BakeCommand, AllRaysMissingFailsAndWritesNothing) {
    const Pair pair("bake_cmd_miss");
    // A high sphere far from the low one.
    Mesh far = makeUvSphere(16, 8, 1.0f);
    for (glm::vec3& p : far.positions) p += glm::vec3(10, 0, 0);
    far.uvSets.clear();
    writeObj(pair.high, far);
    const CommandResult r = runMeso(pair.args("-o '" + (pair.dir / "n.png") + "' --json"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("every ray missed"), std::string::npos) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["hits"].get<int>(), 0);
    EXPECT_EQ(listFiles(pair.dir.path()), "high.obj low.obj");
    const CommandResult allowed =
        runMeso(pair.args("-o '" + (pair.dir / "n.png") + "' --allow-misses -q"));
    EXPECT_EQ(allowed.exitCode, 0) << allowed.err;
    EXPECT_EQ(listFiles(pair.dir.path()), "high.obj low.obj n.png");
}

TEST(BakeCommand, OverlappingUvsAreWarnedAbout) {
    const Pair pair("bake_cmd_overlap");
    // Two copies of the sphere on the same UVs.
    Mesh twice = makeUvSphere(12, 6, 1.0f), copy = twice;
    const uint32_t base = uint32_t(twice.positions.size());
    twice.positions.insert(twice.positions.end(), copy.positions.begin(), copy.positions.end());
    twice.normals.insert(twice.normals.end(), copy.normals.begin(), copy.normals.end());
    twice.uvSets[0].insert(twice.uvSets[0].end(), copy.uvSets[0].begin(), copy.uvSets[0].end());
    for (uint32_t i : copy.indices) twice.indices.push_back(base + i);
    writeObj(pair.low, twice);
    const CommandResult r = runMeso(pair.args("-o '" + (pair.dir / "n.png") + "'"));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("warning: "), std::string::npos);
    EXPECT_NE(r.err.find("overlapping"), std::string::npos) << r.err;
}

// The pair's low sphere with every triangle on its own corners and the triangles of the
// sphere's eastern half (UV centroid u > 0.5) moved one tile right, into UDIM 1002.
void writeTwoTileSphere(const std::string& path, bool doubleEast = false) {
    const Mesh sphere = makeUvSphere(24, 12, 1.0f);
    Mesh split;
    split.uvSets.resize(1);
    for (size_t t = 0; t < sphere.triangleCount(); ++t) {
        float u = 0;
        for (int k = 0; k < 3; ++k) u += sphere.uvSets[0][sphere.indices[3 * t + size_t(k)]].x;
        const glm::vec2 shift(u / 3 > 0.5f ? 1.0f : 0.0f, 0.0f);
        for (int k = 0; k < 3; ++k) {
            const uint32_t v = sphere.indices[3 * t + size_t(k)];
            split.indices.push_back(uint32_t(split.positions.size()));
            split.positions.push_back(sphere.positions[v]);
            split.normals.push_back(sphere.normals[v]);
            split.uvSets[0].push_back(sphere.uvSets[0][v] + shift);
        }
    }
    if (doubleEast) // a second copy of the eastern half, on the same UVs in tile 1002
        for (size_t c = 0, n = split.indices.size(); c < n; c += 3)
            if (split.uvSets[0][split.indices[c]].x >= 1.0f)
                for (size_t k = c; k < c + 3; ++k) {
                    const uint32_t v = split.indices[k];
                    split.indices.push_back(uint32_t(split.positions.size()));
                    split.positions.push_back(split.positions[v] * 1.001f);
                    split.normals.push_back(split.normals[v]);
                    split.uvSets[0].push_back(split.uvSets[0][v]);
                }
    writeObj(path, split);
}

TEST(BakeCommand, UdimWritesOneFileSetPerTileOnOneHeightRange) {
    const Pair pair("bake_cmd_udim");
    writeTwoTileSphere(pair.low);
    const CommandResult plain = runMeso(pair.args("-o '" + (pair.dir / "plain.png") + "'"));
    EXPECT_EQ(plain.exitCode, 0) << plain.err;
    EXPECT_NE(plain.err.find("outside [0,1]"), std::string::npos) << plain.err;
    EXPECT_NE(plain.err.find("--udim"), std::string::npos) << plain.err;

    const CommandResult r = runMeso(
        pair.args("--udim -o '" + (pair.dir / "m.png") + "' --map normal --map height --json -q"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["udim_tiles"], nlohmann::json({1001, 1002}));
    EXPECT_EQ(j["outputs"].size(), 4u);
    EXPECT_EQ(listFiles(pair.dir.path()), "high.obj low.obj m_height.1001.png m_height.1002.png "
                                          "m_normal.1001.png m_normal.1002.png plain.png");
    // Each tile holds its half of the sphere: about half of the texels of its square.
    Result<LoadedImage> west = readImage(pair.dir / "m_height.1001.png");
    Result<LoadedImage> east = readImage(pair.dir / "m_height.1002.png");
    ASSERT_TRUE(west.ok() && east.ok());
    const auto range = j["height_range"];
    for (const LoadedImage* tile : {&*west, &*east}) {
        EXPECT_EQ(tile->info.metadata.at("height_min"), fmt::format("{}", range[0].get<float>()));
        EXPECT_EQ(tile->info.metadata.at("height_max"), fmt::format("{}", range[1].get<float>()));
    }

    const CommandResult named =
        runMeso(pair.args("--udim -o '" + (pair.dir / "tile_<UDIM>_n.png") + "' -q"));
    EXPECT_EQ(named.exitCode, 0) << named.err;
    EXPECT_TRUE(std::filesystem::exists(pair.dir / "tile_1001_n.png"));
    EXPECT_TRUE(std::filesystem::exists(pair.dir / "tile_1002_n.png"));
}

// The western tile is baked from the same triangles, rays and frames as the plain bake of the
// [0, 1]² square: the same bytes.
TEST(BakeCommand, UdimTile1001EqualsThePlainBake) {
    const Pair pair("bake_cmd_udim_same");
    writeTwoTileSphere(pair.low);
    ASSERT_EQ(runMeso(pair.args("-o '" + (pair.dir / "plain.png") + "' -q")).exitCode, 0);
    ASSERT_EQ(runMeso(pair.args("--udim -o '" + (pair.dir / "u.png") + "' -q")).exitCode, 0);
    EXPECT_EQ(readBytes(pair.dir / "plain.png"), readBytes(pair.dir / "u.1001.png"));
    EXPECT_NE(readBytes(pair.dir / "u.1001.png"), readBytes(pair.dir / "u.1002.png"));
}

// Several tiles are written under temporary names and committed together: when every ray of
// every tile misses, no tile's file is left behind.
TEST(BakeCommand, UdimTilesThatAllMissWriteNothing) {
    const Pair pair("bake_cmd_udim_miss");
    writeTwoTileSphere(pair.low);
    Mesh far = makeUvSphere(16, 8, 1.0f);
    for (glm::vec3& p : far.positions) p += glm::vec3(10, 0, 0);
    far.uvSets.clear();
    writeObj(pair.high, far);
    const CommandResult r =
        runMeso(pair.args("--udim -o '" + (pair.dir / "n.png") + "' --map normal --map height"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("every ray missed"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(pair.dir.path()), "high.obj low.obj");
}

TEST(BakeCommand, UdimWarnsAboutOverlapInsideATile) {
    const Pair pair("bake_cmd_udim_overlap");
    writeTwoTileSphere(pair.low, true);
    const CommandResult r = runMeso(pair.args("--udim -o '" + (pair.dir / "n.png") + "'"));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("of UDIM tile 1002 is covered by overlapping triangles"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find("tile 1001 is covered"), std::string::npos) << r.err;
}

TEST(BakeCommand, UdimWithGltfIsAUsageError) {
    const Pair pair("bake_cmd_udim_gltf");
    writeTwoTileSphere(pair.low);
    const CommandResult r = runMeso(pair.args("--udim -o '" + (pair.dir / "n.png") + "' --gltf '" +
                                              (pair.dir / "low.glb") + "'"));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("UDIM"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(pair.dir.path()), "high.obj low.obj");
}

TEST(BakeCommand, NeverOverwritesAnInput) {
    const Pair pair("bake_cmd_overwrite");
    const std::string before = readBytes(pair.low);
    const CommandResult r = runMeso(pair.args("-o '" + pair.low + "'"));
    EXPECT_EQ(r.exitCode, 4);
    EXPECT_EQ(readBytes(pair.low), before);
    // An image input (the skew mask) named as the output.
    Image mask(8, 8, 1);
    ASSERT_TRUE(writeImage(pair.dir / "mask.png", mask, {}).ok());
    const std::string maskBefore = readBytes(pair.dir / "mask.png");
    const CommandResult m = runMeso(pair.args("-o '" + (pair.dir / "mask.png") + "' --skew-mask '" +
                                              (pair.dir / "mask.png") + "'"));
    EXPECT_EQ(m.exitCode, 4) << m.err;
    EXPECT_EQ(readBytes(pair.dir / "mask.png"), maskBefore);
}

TEST(BakeCommand, MatchByNameWithoutPartsIsRefused) {
    const Pair pair("bake_cmd_match_noparts");
    const CommandResult r = runMeso(pair.args("-o '" + (pair.dir / "n.png") + "' --match name"));
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("--match name needs named parts"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("low.obj"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(pair.dir.path()), "high.obj low.obj");
    const CommandResult bad = runMeso(pair.args("-o '" + (pair.dir / "n.png") + "' --match mesh"));
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_EQ(listFiles(pair.dir.path()), "high.obj low.obj");
}

TEST(BakeCommand, MatchNoneIsTheDefaultAndBakesTheSameBytes) {
    const Pair pair("bake_cmd_match_none");
    ASSERT_EQ(runMeso(pair.args("-o '" + (pair.dir / "a.png") + "' -q")).exitCode, 0);
    ASSERT_EQ(runMeso(pair.args("-o '" + (pair.dir / "b.png") + "' -q --match none")).exitCode, 0);
    EXPECT_EQ(readBytes(pair.dir / "a.png"), readBytes(pair.dir / "b.png"));
}

// A high sphere in two named parts with two materials (one textured), vertex colours, and a
// coarse low sphere, as OBJ + MTL + PNG.
struct AttributePair {
    ScratchDir dir;
    std::string low, high;
    explicit AttributePair(const std::string& name, const std::string& texture = "tex.png")
        : dir(name), low(dir / "low.obj"), high(dir / "high.obj") {
        writeObj(low, makeUvSphere(24, 12, 1.0f));
        Image tex(4, 4, 3);
        for (float& v : tex.values()) v = 0.6f; // code 153
        EXPECT_TRUE(writeImage(dir / "tex.png", tex, {}).ok());
        writeFile(dir / "high.mtl", "newmtl plain\nKd 0.8 0.4 0.2\nnewmtl printed\nKd 0.5 1 1\n"
                                    "map_Kd " +
                                        texture + "\n");
        const Mesh dense = makeUvSphere(96, 48, 1.02f);
        std::ofstream out(high);
        out << "mtllib high.mtl\n";
        for (const glm::vec3& p : dense.positions)
            out << "v " << p.x << ' ' << p.y << ' ' << p.z << " 0.2 0.4 0.6\n";
        for (const glm::vec2& t : dense.uvSets[0]) out << "vt " << t.x << ' ' << t.y << '\n';
        // The northern half is part "cap" in "printed", the southern "base" in "plain".
        for (const bool north : {true, false}) {
            out << (north ? "o cap\nusemtl printed\n" : "o base\nusemtl plain\n");
            for (size_t t = 0; t < dense.triangleCount(); ++t) {
                const uint32_t* i = &dense.indices[3 * t];
                const float y =
                    dense.positions[i[0]].y + dense.positions[i[1]].y + dense.positions[i[2]].y;
                if ((y > 0) != north) continue;
                out << "f " << i[0] + 1 << '/' << i[0] + 1 << ' ' << i[1] + 1 << '/' << i[1] + 1
                    << ' ' << i[2] + 1 << '/' << i[2] + 1 << '\n';
            }
        }
    }
    std::string args(const std::string& extra) const {
        return "bake --high '" + high + "' --low '" + low + "' --extrude 0.1 --size 64 " + extra;
    }
};

glm::ivec3 codesAt(const Image& image, int x, int y) {
    const float* p = image.pixel(x, y);
    return glm::ivec3(glm::round(glm::vec3(p[0], p[1], p[2]) * 255.0f));
}

TEST(BakeAttributeMaps, IdsColoursAndTexturesLandOnTheirCodes) {
    const AttributePair pair("bake_cmd_attributes");
    const CommandResult r = runMeso(pair.args(
        "-o '" + (pair.dir / "a.png") +
        "' -q --samples 4 --map part-id --map material-id --map vertex-color --map base-color "
        "--map curvature --map position"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const glm::ivec3 cap = glm::ivec3(glm::round(idPaletteColor("cap") * 255.0f));
    const glm::ivec3 base = glm::ivec3(glm::round(idPaletteColor("base") * 255.0f));
    const glm::ivec3 printed = glm::ivec3(glm::round(idPaletteColor("printed") * 255.0f));
    const glm::ivec3 plain = glm::ivec3(glm::round(idPaletteColor("plain") * 255.0f));
    const auto read = [&](const char* map) {
        Result<LoadedImage> image = readImage(pair.dir / (std::string("a_") + map + ".png"));
        EXPECT_TRUE(image.ok()) << map;
        return image.ok() ? *image : LoadedImage{};
    };
    // Ids: every texel, padding included, holds one palette colour (or is empty), the cap's
    // in the top half of the atlas (v > 0.5 is the north) and the base's in the bottom half.
    for (const auto& [map, north, south] :
         {std::tuple{"part-id", cap, base}, std::tuple{"material-id", printed, plain}}) {
        const LoadedImage ids = read(map);
        EXPECT_EQ(ids.info.colorSpaceTag, "sRGB") << map;
        int counted[2] = {0, 0};
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                const glm::ivec3 c = codesAt(ids.image, x, y);
                if (c == glm::ivec3(0)) continue;
                ASSERT_TRUE(c == north || c == south) << map << " " << x << "," << y;
                if (y < 28) {
                    ++counted[0];
                    EXPECT_EQ(c, north) << map << " " << x << "," << y;
                }
                if (y >= 36) {
                    ++counted[1];
                    EXPECT_EQ(c, south) << map << " " << x << "," << y;
                }
            }
        EXPECT_GT(counted[0] + counted[1], 3000) << map;
    }
    // Vertex colours: the file's codes (0.2 0.4 0.6) everywhere the sphere is covered.
    const LoadedImage colors = read("vertex-color");
    EXPECT_EQ(codesAt(colors.image, 10, 10), glm::ivec3(51, 102, 153));
    EXPECT_EQ(codesAt(colors.image, 50, 50), glm::ivec3(51, 102, 153));
    // Base colour: north = texture (code 153) × (0.5, 1, 1) in linear; south = Kd.
    const LoadedImage baseColor = read("base-color");
    const auto encode = [](float linear) { return int(std::lround(255 * linearToSrgb(linear))); };
    const float tex = srgbToLinear(0.6f);
    EXPECT_EQ(codesAt(baseColor.image, 20, 10), glm::ivec3(encode(0.5f * tex), 153, 153));
    EXPECT_EQ(codesAt(baseColor.image, 20, 54),
              glm::ivec3(encode(0.8f), encode(0.4f), encode(0.2f)));
    // Each map carries its own scale.
    const LoadedImage curvature = read("curvature");
    EXPECT_EQ(curvature.info.metadata.count("curvature_scale"), 1u);
    EXPECT_EQ(curvature.info.metadata.count("position_min"), 0u);
    EXPECT_EQ(read("position").info.bitsPerChannel, 16);
}

// Writes `mesh` as OBJ in two parts: the triangles above y = 0 as `north`, the rest `south`.
void writeTwoPartObj(const std::string& path, const Mesh& mesh, const std::string& north,
                     const std::string& south) {
    std::ofstream out(path);
    out.precision(9);
    for (const glm::vec3& p : mesh.positions)
        out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const glm::vec2& t : mesh.uvSets[0]) out << "vt " << t.x << ' ' << t.y << '\n';
    for (const bool top : {true, false}) {
        out << "o " << (top ? north : south) << '\n';
        for (size_t t = 0; t < mesh.triangleCount(); ++t) {
            const uint32_t* i = &mesh.indices[3 * t];
            if ((mesh.positions[i[0]].y + mesh.positions[i[1]].y + mesh.positions[i[2]].y > 0) !=
                top)
                continue;
            out << "f " << i[0] + 1 << '/' << i[0] + 1 << ' ' << i[1] + 1 << '/' << i[1] + 1 << ' '
                << i[2] + 1 << '/' << i[2] + 1 << '\n';
        }
    }
}

TEST(BakeGroupsCommand, ListedGroupsBakeAsNameMatchingAndBadOnesWriteNothing) {
    const ScratchDir dir("bake_cmd_groups");
    const std::string low = dir / "low.obj", high = dir / "high.obj";
    writeTwoPartObj(low, makeUvSphere(24, 12, 1.0f), "cap_low", "base_low");
    writeTwoPartObj(high, makeUvSphere(96, 48, 1.02f), "cap_high", "base_high");
    const std::string common =
        "bake --high '" + high + "' --low '" + low + "' --extrude 0.1 --size 64 -q ";
    ASSERT_EQ(runMeso(common + "--match name -o '" + (dir / "a.png") + "'").exitCode, 0);
    writeFile(dir / "job.json",
              "{\"high\": \"high.obj\", \"low\": \"low.obj\", \"output\": "
              "\"b.png\", \"size\": 64, \"extrude\": 0.1, \"groups\": ["
              "{\"name\": \"cap\", \"low\": [\"cap_low\"], \"high\": [\"cap_high\"]},"
              "{\"name\": \"base\", \"low\": \"base_low\", \"high\": \"base_high\"}]}");
    const CommandResult r = runMeso("bake --job '" + (dir / "job.json") + "' -q");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readBytes(dir / "a.png"), readBytes(dir / "b.png"));

    CommandResult bad =
        runMeso(common + "-o '" + (dir / "c.png") +
                "' --groups '[{\"low\": [\"cap_low\"], \"high\": [\"top_high\"]}]'");
    EXPECT_EQ(bad.exitCode, 3);
    EXPECT_NE(bad.err.find("names high part 'top_high', which the high mesh does not have"),
              std::string::npos)
        << bad.err;
    EXPECT_NE(bad.err.find("high.obj"), std::string::npos) << bad.err;
    bad = runMeso(common + "-o '" + (dir / "c.png") +
                  "' --groups '[{\"low\": [\"cap_low\"], \"hihg\": [\"cap_high\"]}]'");
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("unknown key 'hihg'"), std::string::npos) << bad.err;
    EXPECT_EQ(listFiles(dir.path()), "a.png b.png high.obj job.json low.obj");
}

TEST(BakeGroupsCommand, ALowPartWithoutUvsIsNamed) {
    const ScratchDir dir("bake_cmd_part_without_uvs");
    // Part b_low's face has no vt, as an exporter writes a part that was never unwrapped.
    const std::string obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 0.5 0\nvt 0.5 1\n"
                            "o a_low\nf 1/1 2/2 3/3\no b_low\nf 1 3 4\n";
    writeFile(dir / "low.obj", obj);
    std::string high = obj;
    for (size_t at; (at = high.find("_low")) != std::string::npos;) high.replace(at, 4, "_high");
    writeFile(dir / "high.obj", high);
    const CommandResult r =
        runMeso("bake --high '" + (dir / "high.obj") + "' --low '" + (dir / "low.obj") + "' -o '" +
                (dir / "n.png") + "' --size 32 --match name");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("low part 'b_low' has no UVs"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("'a_low' has no UVs"), std::string::npos) << r.err;
}

TEST(BakeAttributeMaps, VertexColorWithoutColoursIsRefused) {
    const Pair pair("bake_cmd_no_colours");
    const CommandResult r =
        runMeso(pair.args("-o '" + (pair.dir / "n.png") + "' --map vertex-color"));
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("needs vertex colours"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("high.obj"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(pair.dir.path()), "high.obj low.obj");
}

TEST(BakeAttributeMaps, UnreadableTextureWarnsAndUsesTheFactor) {
    const AttributePair pair("bake_cmd_missing_texture", "missing.png");
    const CommandResult r =
        runMeso(pair.args("-o '" + (pair.dir / "b.png") + "' --map base-color"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("cannot read the base-colour texture of material 'printed'"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("missing.png"), std::string::npos) << r.err;
    Result<LoadedImage> image = readImage(pair.dir / "b.png");
    ASSERT_TRUE(image.ok());
    const auto encode = [](float linear) { return int(std::lround(255 * linearToSrgb(linear))); };
    EXPECT_EQ(codesAt(image->image, 20, 10), glm::ivec3(encode(0.5f), 255, 255));
}

} // namespace
} // namespace meso::test

namespace meso::test {

TEST(BakeJobFile, ASavedPresetReplaysTheBakeByteForByte) {
    const Pair pair("bake_job_replay");
    const std::string preset = pair.dir / "preset.json";
    ASSERT_EQ(runMeso(pair.args("-o '" + (pair.dir / "a.png") +
                                "' --map normal --map height --map ao --ao-rays 4 --samples 4 "
                                "--padding 3 --y dx --bits 16 --save-job '" +
                                preset + "' -q"))
                  .exitCode,
              0);
    const nlohmann::json saved = nlohmann::json::parse(readBytes(preset));
    EXPECT_EQ(saved["high"], "high.obj"); // relative to the preset's folder
    EXPECT_EQ(saved["map"], nlohmann::json::array({"normal", "height", "ao"}));
    EXPECT_EQ(saved["y"], "dx");
    EXPECT_EQ(saved["samples"], 4);

    // Replayed from another folder, with only the output changed by a flag.
    const CommandResult r =
        runMeso("bake --job '" + preset + "' -o '" + (pair.dir / "b.png") + "' -q");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* map : {"normal", "height", "ao"}) {
        const std::string a = readBytes(pair.dir / (std::string("a_") + map + ".png"));
        EXPECT_FALSE(a.empty()) << map;
        EXPECT_EQ(a, readBytes(pair.dir / (std::string("b_") + map + ".png"))) << map;
    }
}

TEST(BakeJobFile, FlagsOverrideThePreset) {
    const Pair pair("bake_job_override");
    const std::string preset = pair.dir / "p.json";
    writeFile(preset, "{\"high\": \"high.obj\", \"low\": \"low.obj\", \"output\": \"p.png\", "
                      "\"size\": 64, \"extrude\": 0.1}");
    const CommandResult r =
        runMeso("bake --job '" + preset + "' --size 32 -o '" + (pair.dir / "q.png") + "' -q");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(listFiles(pair.dir.path()), "high.obj low.obj p.json q.png");
    Result<LoadedImage> image = readImage(pair.dir / "q.png");
    ASSERT_TRUE(image.ok());
    EXPECT_EQ(image->image.width(), 32);
}

TEST(BakeJobFile, BadPresetsGetOneUsageLineNamingTheFile) {
    const Pair pair("bake_job_bad");
    const std::string preset = pair.dir / "bad.json";
    writeFile(preset, "{\"high\": \"high.obj\", \"low\": \"low.obj\", \"output\": \"x.png\", "
                      "\"sampels\": 4}");
    CommandResult r = runMeso("bake --job '" + preset + "'");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("unknown option 'sampels'; did you mean 'samples'?"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
    writeFile(preset, "{\"high\": ");
    r = runMeso("bake --job '" + preset + "'");
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("is not valid JSON"), std::string::npos) << r.err;
    writeFile(preset, "{\"high\": \"high.obj\", \"low\": \"low.obj\", \"output\": \"x.png\", "
                      "\"map\": [\"normal\", \"curvy\"]}");
    r = runMeso("bake --job '" + preset + "'");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("'curvy' is not one of"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(pair.dir.path()), "bad.json high.obj low.obj");
}

TEST(BakeJobApi, AnInMemoryBakeGivesTheFloatsOfA32BitFile) {
    const Pair pair("bake_job_memory");
    ASSERT_EQ(runMeso(pair.args("-o '" + (pair.dir / "f.exr") +
                                "' --map normal --map height --bits 32 --samples 4 -q"))
                  .exitCode,
              0);
    BakeJob job;
    job.high = pair.high, job.low = pair.low, job.output = pair.dir / "unused.exr";
    job.maps = {BakeMap::kNormal, BakeMap::kHeight};
    job.extrude = 0.1f, job.size = 64, job.samples = 4, job.bits = 32;
    RunBakeOptions run;
    run.writeFiles = false;
    run.keepImages = true;
    Result<BakeJobResult> result = runBakeJob(job, run);
    ASSERT_TRUE(result.ok()) << result.error().message();
    EXPECT_TRUE(result->outputs.empty());
    EXPECT_EQ(listFiles(pair.dir.path()), "f_height.exr f_normal.exr high.obj low.obj");
    ASSERT_EQ(result->images.size(), 2u);
    for (const BakedImage& baked : result->images) {
        Result<LoadedImage> file =
            readImage(pair.dir / (std::string("f_") + toString(baked.map) + ".exr"));
        ASSERT_TRUE(file.ok());
        ASSERT_EQ(file->image.values().size(), baked.image.values().size());
        EXPECT_TRUE(std::equal(baked.image.values().begin(), baked.image.values().end(),
                               file->image.values().begin()))
            << toString(baked.map);
    }
}

TEST(BakeJobApi, BadValuesAreUsageErrorsBeforeAnyFileIsRead) {
    BakeJob job;
    job.high = "missing-high.obj", job.low = "missing-low.obj", job.output = "x.png";
    job.samples = 3;
    Result<BakeJobResult> r = runBakeJob(job);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind, ErrorKind::kUsage);
    job.samples = 4;
    job.padding = -5;
    r = runBakeJob(job);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().problem.find("--padding takes a texel count or 'full'"), std::string::npos)
        << r.error().problem;
    job.padding = 16;
    job.output.clear();
    r = runBakeJob(job);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().problem.find("needs --output"), std::string::npos) << r.error().problem;
}

TEST(BakeJobApi, OutputNamesFollowTheMapsAndTiles) {
    BakeJob job;
    job.output = "out/low.png";
    EXPECT_EQ(bakeOutputPath(job, BakeMap::kNormal), "out/low.png");
    job.maps = {BakeMap::kNormal, BakeMap::kDisplacement};
    EXPECT_EQ(bakeOutputPath(job, BakeMap::kNormal), "out/low_normal.png");
    EXPECT_EQ(bakeOutputPath(job, BakeMap::kDisplacement), "out/low_displacement.exr");
    EXPECT_EQ(bakeOutputPath(job, BakeMap::kNormal, 1002), "out/low_normal.1002.png");
    job.output = "out/<UDIM>_low.png";
    job.maps = {BakeMap::kNormal};
    EXPECT_EQ(bakeOutputPath(job, BakeMap::kNormal, 1011), "out/1011_low.png");
}

} // namespace meso::test
