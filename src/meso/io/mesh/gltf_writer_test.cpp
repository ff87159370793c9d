#include <meso/io/mesh/gltf_writer.h>

#include <meso/io/image/image_io.h>
#include <meso/tangent/tangent_space.h>
#include <meso_support/mesh/procedural.h>

#include "support/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

namespace meso {

namespace {

// The Khronos validator's report of `file` ({"errors", "warnings", ...}), or null when node or
// the validator is missing.
nlohmann::json validatorReport(const std::string& file, const test::ScratchDir& dir) {
    const std::string reference = test::sourcePath("tests/reference");
    if (!std::filesystem::exists(reference + "/node_modules/gltf-validator/package.json"))
        return nullptr;
    const std::string log = dir / "validator.json";
    const std::string command =
        "node '" + reference + "/gltf_validate.js' '" + file + "' > '" + log + "' 2>&1";
    if (std::system(command.c_str()) == -1) return nullptr;
    std::ifstream in(log);
    return nlohmann::json::parse(in, nullptr, false);
}

std::string writeTexture(const test::ScratchDir& dir, const std::string& name, int channels,
                         float value) {
    Image image(8, 8, channels);
    for (float& v : image.values()) v = value;
    const std::string path = dir / name;
    EXPECT_TRUE(writeImage(path, image, {}).ok());
    return path;
}

// A whole baked material: base colour with alpha, an ORM texture shared by occlusion and
// metallic-roughness, normal and emissive, alpha-tested.
GltfWriteOptions fullMaterial(const test::ScratchDir& dir) {
    GltfWriteOptions options;
    GltfMaterial& m = options.material;
    m.baseColorTexture = writeTexture(dir, "base.png", 4, 0.8f);
    m.metallicRoughnessTexture = writeTexture(dir, "orm.png", 3, 0.5f);
    m.occlusionTexture = m.metallicRoughnessTexture;
    m.normalTexture = writeTexture(dir, "normal.png", 3, 0.5f);
    m.emissiveTexture = writeTexture(dir, "emissive.png", 3, 0.2f);
    m.emissiveFactor = glm::vec3(1.0f);
    m.metallicFactor = 1.0f;
    m.roughnessFactor = 1.0f;
    m.alphaMode = GltfAlphaMode::kMask;
    m.alphaCutoff = 0.4f;
    return options;
}

Mesh texturedSphere() {
    Result<Mesh> mesh = withTangents(makeUvSphere(16, 8), TangentMethod::kMikkTSpace);
    EXPECT_TRUE(mesh.ok());
    return mesh.ok() ? std::move(*mesh) : Mesh{};
}

} // namespace

TEST(GltfWriter, WholeMaterialPassesTheValidatorWithoutWarnings) {
    const test::ScratchDir dir("gltf-writer-material");
    const GltfWriteOptions options = fullMaterial(dir);
    for (const char* name : {"low.gltf", "low.glb"}) {
        const std::string path = dir / name;
        ASSERT_TRUE(writeGltf(path, texturedSphere(), options).ok()) << name;
        const nlohmann::json report = validatorReport(path, dir);
        if (report.is_null()) GTEST_SKIP() << "the glTF validator is not installed";
        EXPECT_EQ(report.value("errors", -1), 0) << name << ": " << report.dump();
        EXPECT_EQ(report.value("warnings", -1), 0) << name << ": " << report.dump();
    }
}

TEST(GltfWriter, EverySlotPointsAtItsImageAndSharedFilesAreOneImage) {
    const test::ScratchDir dir("gltf-writer-slots");
    const std::string path = dir / "low.gltf";
    ASSERT_TRUE(writeGltf(path, texturedSphere(), fullMaterial(dir)).ok());
    std::ifstream in(path);
    const nlohmann::json gltf = nlohmann::json::parse(in);
    ASSERT_EQ(gltf["images"].size(), 4u); // base, orm (twice), normal, emissive
    const nlohmann::json& m = gltf["materials"][0];
    const auto uri = [&](const nlohmann::json& slot) {
        const int texture = slot["index"].get<int>();
        return gltf["images"][gltf["textures"][texture]["source"].get<int>()]["uri"]
            .get<std::string>();
    };
    EXPECT_EQ(uri(m["pbrMetallicRoughness"]["baseColorTexture"]), "base.png");
    EXPECT_EQ(uri(m["pbrMetallicRoughness"]["metallicRoughnessTexture"]), "orm.png");
    EXPECT_EQ(uri(m["occlusionTexture"]), "orm.png");
    EXPECT_EQ(uri(m["normalTexture"]), "normal.png");
    EXPECT_EQ(uri(m["emissiveTexture"]), "emissive.png");
    EXPECT_EQ(m["alphaMode"], "MASK");
    EXPECT_NEAR(m["alphaCutoff"].get<double>(), 0.4, 1e-6);
}

TEST(GltfWriter, NoTexturesGiveAPlainMaterial) {
    const test::ScratchDir dir("gltf-writer-plain");
    const std::string path = dir / "plain.gltf";
    ASSERT_TRUE(writeGltf(path, texturedSphere()).ok());
    std::ifstream in(path);
    const nlohmann::json gltf = nlohmann::json::parse(in);
    EXPECT_FALSE(gltf.contains("images"));
    EXPECT_NEAR(gltf["materials"][0]["pbrMetallicRoughness"]["roughnessFactor"].get<double>(), 0.5,
                1e-6);
}

TEST(GltfWriter, ATextureGltfCannotHoldIsRefusedAndNothingIsWritten) {
    const test::ScratchDir dir("gltf-writer-refused");
    GltfWriteOptions options;
    options.material.normalTexture = dir / "normal.exr";
    const Status s = writeGltf(dir / "low.glb", texturedSphere(), options);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::kOutput);
    EXPECT_NE(s.error().message().find("a glTF texture must be a .png or .jpg image"),
              std::string::npos)
        << s.error().message();
    options.material.normalTexture = dir / "missing.png";
    const Status missing = writeGltf(dir / "low.glb", texturedSphere(), options);
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().kind, ErrorKind::kInput);
    EXPECT_EQ(test::listFiles(dir.path()), "");
}

TEST(GltfWriter, AGlbEmbedsAStagedTextureUnderItsFinalName) {
    const test::ScratchDir dir("gltf-writer-staged");
    GltfWriteOptions options;
    options.material.normalTexture = dir / "n.png"; // not there yet: the bake commits it last
    options.stagedTextures[options.material.normalTexture] =
        writeTexture(dir, "n.png.staged.png", 3, 0.5f);
    ASSERT_TRUE(writeGltf(dir / "low.glb", texturedSphere(), options).ok());
    const std::string glb = test::readBytes(dir / "low.glb");
    const std::string png = test::readBytes(dir / "n.png.staged.png");
    EXPECT_NE(glb.find(png), std::string::npos); // the staged bytes, embedded
    // A .gltf names the final file.
    ASSERT_TRUE(writeGltf(dir / "low.gltf", texturedSphere(), options).ok());
    EXPECT_NE(test::readBytes(dir / "low.gltf").find("\"uri\": \"n.png\""), std::string::npos);
}

} // namespace meso
