// End-to-end tests of `meso tangents` and the tangent report of `meso info`: the glTF it writes
// passes the Khronos validator, its tangents read back as MikkTSpace's, and bad input fails with
// one line, the right exit code and no file written.
#include "support/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace meso::test {
namespace {

std::string referenceDir() { return sourcePath("tests/reference"); }

// Why the validator cannot run, or empty.
std::string validatorMissing() {
    if (std::system("node --version > /dev/null 2>&1") != 0) return "node is not installed";
    if (!std::filesystem::exists(referenceDir() + "/node_modules/gltf-validator/package.json"))
        return "npm package gltf-validator missing (run npm ci in tests/reference)";
    return {};
}

struct ValidatorReport {
    int exitCode = -1;
    nlohmann::json report;
};

ValidatorReport validate(const std::string& file, const ScratchDir& dir) {
    const std::string log = dir / "validator.json";
    const std::string command =
        "node '" + referenceDir() + "/gltf_validate.js' '" + file + "' > '" + log + "' 2>&1";
    const int status = std::system(command.c_str());
    ValidatorReport r;
    r.exitCode = WEXITSTATUS(status);
    std::ifstream in(log);
    r.report = nlohmann::json::parse(in, nullptr, false);
    return r;
}

// A unit quad in two triangles without UVs.
const char* kQuadWithoutUvs = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
                              "f 1//1 2//1 3//1\nf 1//1 3//1 4//1\n";

void expectValid(const std::string& extension) {
    if (const std::string why = validatorMissing(); !why.empty())
        GTEST_SKIP() << "glTF validator unavailable: " << why;
    ScratchDir dir("tangents-valid" + extension);
    const std::string out = dir / ("sphere" + extension);
    const CommandResult r =
        runMeso("tangents '" + sourcePath("data/sample/sphere.obj") + "' -o '" + out + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const ValidatorReport v = validate(out, dir);
    ASSERT_TRUE(v.report.is_object()) << "validator output unreadable";
    std::printf("validator on %s: %d errors, %d warnings, %d infos\n", extension.c_str(),
                v.report["errors"].get<int>(), v.report["warnings"].get<int>(),
                v.report["infos"].get<int>());
    EXPECT_EQ(v.report["errors"].get<int>(), 0) << v.report.dump(1);
    EXPECT_EQ(v.exitCode, 0);
}

TEST(TangentsCommand, GltfPassesTheKhronosValidator) { expectValid(".gltf"); }
TEST(TangentsCommand, GlbPassesTheKhronosValidator) { expectValid(".glb"); }

TEST(TangentsCommand, ValidatorCatchesABrokenFile) {
    if (const std::string why = validatorMissing(); !why.empty())
        GTEST_SKIP() << "glTF validator unavailable: " << why;
    ScratchDir dir("tangents-broken");
    const std::string bad = dir / "bad.gltf";
    writeFile(
        bad,
        R"({"asset":{"version":"2.0"},"meshes":[{"primitives":[{"attributes":{"POSITION":7}}]}]})");
    const ValidatorReport v = validate(bad, dir);
    ASSERT_TRUE(v.report.is_object());
    EXPECT_GT(v.report["errors"].get<int>(), 0);
    EXPECT_EQ(v.exitCode, 1);
}

nlohmann::json infoJson(const std::string& file) {
    const CommandResult r = runMeso("info --json '" + file + "'");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return nlohmann::json::parse(r.out, nullptr, false);
}

TEST(TangentsCommand, InfoReportsAgreementWithMikkTSpace) {
    ScratchDir dir("tangents-info");
    const std::string out = dir / "sphere.glb";
    ASSERT_EQ(runMeso("tangents '" + sourcePath("data/sample/sphere.obj") + "' -o '" + out + "'")
                  .exitCode,
              0);
    const nlohmann::json j = infoJson(out);
    ASSERT_TRUE(j.contains("tangent_agreement")) << j.dump();
    const auto& a = j["tangent_agreement"];
    EXPECT_TRUE(a["agrees"].get<bool>());
    EXPECT_LE(a["max_angle_rad"].get<double>(), 1e-4);
    EXPECT_EQ(a["sign_mismatches"].get<size_t>(), 0u);
    const CommandResult text = runMeso("info '" + out + "'");
    EXPECT_NE(text.out.find("vs MikkTSpace (UV set 0): agrees"), std::string::npos) << text.out;
}

TEST(TangentsCommand, InfoReportsLengyelTangentsAsDifferent) {
    ScratchDir dir("tangents-info-lengyel");
    const std::string out = dir / "sphere.gltf";
    ASSERT_EQ(runMeso("tangents '" + sourcePath("data/sample/sphere.obj") + "' -o '" + out +
                      "' --method lengyel")
                  .exitCode,
              0);
    const nlohmann::json j = infoJson(out);
    ASSERT_TRUE(j.contains("tangent_agreement")) << j.dump();
    EXPECT_FALSE(j["tangent_agreement"]["agrees"].get<bool>());
    EXPECT_GT(j["tangent_agreement"]["max_angle_rad"].get<double>(), 1e-3);
}

TEST(TangentsCommand, NoUvsIsAnInputErrorWithAHint) {
    ScratchDir dir("tangents-no-uvs");
    writeFile(dir / "quad.obj", kQuadWithoutUvs);
    const CommandResult r =
        runMeso("tangents '" + (dir / "quad.obj") + "' -o '" + (dir / "q.glb") + "'");
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("error: mesh has no UVs"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--method lengyel"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("quad.obj"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(dir.path()), "quad.obj");
}

TEST(TangentsCommand, NoUvsWithLengyelWarnsAndWrites) {
    ScratchDir dir("tangents-no-uvs-lengyel");
    writeFile(dir / "quad.obj", kQuadWithoutUvs);
    const CommandResult r = runMeso("tangents '" + (dir / "quad.obj") + "' -o '" + (dir / "q.glb") +
                                    "' --method lengyel");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("warning:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("fallback frame"), std::string::npos) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "q.glb"));
}

TEST(TangentsCommand, MissingUvSetIsAnInputError) {
    ScratchDir dir("tangents-uv-set");
    const CommandResult r = runMeso("tangents '" + sourcePath("data/sample/sphere.obj") + "' -o '" +
                                    (dir / "s.glb") + "' --uv-set 3");
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("UV set 3 does not exist"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(dir.path()), "");
}

// (The OBJ reader reads "nan" as 0; 1e39 overflows float to infinity, which it keeps.)
TEST(TangentsCommand, InfiniteNormalIsAnInputError) {
    ScratchDir dir("tangents-nan");
    writeFile(dir / "nan.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 1e39 0 1\n"
                               "f 1/1/1 2/2/1 3/3/1\n");
    const CommandResult r =
        runMeso("tangents '" + (dir / "nan.obj") + "' -o '" + (dir / "n.gltf") + "'");
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("error: NaN or infinite normal"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("nan.obj"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(dir.path()), "nan.obj");
}

TEST(TangentsCommand, MissingInputIsAnInputError) {
    ScratchDir dir("tangents-missing");
    const CommandResult r =
        runMeso("tangents '" + (dir / "nothing.obj") + "' -o '" + (dir / "o.glb") + "'");
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("nothing.obj"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(dir.path()), "");
}

TEST(TangentsCommand, UnknownMethodIsAUsageErrorWithASuggestion) {
    ScratchDir dir("tangents-method");
    const CommandResult r = runMeso("tangents '" + sourcePath("data/sample/sphere.obj") + "' -o '" +
                                    (dir / "s.glb") + "' --method mikkspace");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("did you mean 'mikktspace'?"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(dir.path()), "");
}

TEST(TangentsCommand, WrongOutputExtensionIsAnOutputError) {
    ScratchDir dir("tangents-extension");
    const CommandResult r = runMeso("tangents '" + sourcePath("data/sample/sphere.obj") + "' -o '" +
                                    (dir / "s.obj") + "'");
    EXPECT_EQ(r.exitCode, 4);
    EXPECT_NE(r.err.find(".gltf or .glb"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(dir.path()), "");
}

TEST(TangentsCommand, NeverOverwritesItsInput) {
    ScratchDir dir("tangents-overwrite");
    const std::string file = dir / "in.gltf";
    ASSERT_EQ(runMeso("tangents '" + sourcePath("data/sample/sphere.obj") + "' -o '" + file + "'")
                  .exitCode,
              0);
    const auto before = std::filesystem::file_size(file);
    const CommandResult r = runMeso("tangents '" + file + "' -o '" + file + "'");
    EXPECT_EQ(r.exitCode, 4);
    EXPECT_EQ(std::filesystem::file_size(file), before);
}

TEST(TangentsCommand, TheRetiredLectureNameIsRefusedWithTheMethodsListed) {
    ScratchDir dir("tangents-lecture-name");
    const std::string out = dir / "old.glb";
    const std::string sphere = sourcePath("data/sample/sphere.obj");
    const CommandResult r = runMeso("tangents '" + sphere + "' -o '" + out + "' --method lecture");
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("mikktspace|lengyel"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
}

} // namespace
} // namespace meso::test
