#include <meso/io/isolation/child_reader.h>

#include <meso/io/mesh/assimp_reader.h>
#include "support/mesh_compare.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <thread>
#include <support/test_materials.h>

namespace meso {

namespace {

std::string anyFile() {
    static const test::ScratchDir dir("child-reader");
    const std::string path = dir / "any.bin";
    std::ofstream(path) << "x";
    return path;
}

Mesh twoTriangles() {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    m.uvSets = {{{0, 0}, {1, 0}, {0, 1}, {1, 1}}};
    m.indices = {0, 1, 2, 1, 3, 2};
    m.partNames = {"a", "b"};
    m.trianglePart = {0, 1};
    m.materials = {namedMaterial("steel", glm::vec4(0.5f), "/t/steel.png")};
    m.triangleMaterial = {0, 0};
    m.colorSets = {std::vector<glm::vec4>(4, glm::vec4(0.25f))};
    return m;
}

} // namespace

TEST(ChildReader, HandsTheMeshBackWhole) {
    Result<Mesh> mesh = readMeshInChild(
        anyFile(), [](const std::string&) -> Result<Mesh> { return twoTriangles(); },
        "the test reader");
    ASSERT_TRUE(mesh.ok()) << mesh.error().message();
    test::expectSameMesh(*mesh, twoTriangles());
}

TEST(ChildReader, HandsTheErrorBack) {
    Result<Mesh> mesh = readMeshInChild(
        anyFile(),
        [](const std::string& path) -> Result<Mesh> {
            return inputError(path, "bad thing", "face 3");
        },
        "the test reader");
    ASSERT_FALSE(mesh.ok());
    EXPECT_EQ(mesh.error().message(), "bad thing '" + anyFile() + "' (face 3)");
}

TEST(ChildReader, ACrashBecomesAnInputError) {
    Result<Mesh> mesh = readMeshInChild(
        anyFile(),
        [](const std::string&) -> Result<Mesh> {
            std::raise(SIGSEGV);
            return Mesh{};
        },
        "the test reader");
    ASSERT_FALSE(mesh.ok());
    EXPECT_EQ(mesh.error().kind, ErrorKind::kInput);
    // Under AddressSanitizer the segmentation fault ends in its report and an abort.
    EXPECT_EQ(mesh.error().problem.rfind("the test reader crashed on this file (", 0), 0u)
        << mesh.error().problem;
}

TEST(ChildReader, AnAbortBecomesAnInputError) {
    Result<Mesh> mesh = readMeshInChild(
        anyFile(), [](const std::string&) -> Result<Mesh> { std::abort(); }, "the test reader");
    ASSERT_FALSE(mesh.ok());
    EXPECT_EQ(mesh.error().problem, "the test reader crashed on this file (Aborted)");
}

TEST(ChildReader, AHangIsKilled) {
    Result<Mesh> mesh = readMeshInChild(
        anyFile(),
        [](const std::string&) -> Result<Mesh> {
            for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
        },
        "the test reader", 0.5);
    ASSERT_FALSE(mesh.ok());
    EXPECT_EQ(mesh.error().problem, "the test reader did not finish in 0.5 s on this file");
}

TEST(ChildReader, AssimpIsolatedGivesTheInProcessMesh) {
    // An Assimp-only format: OFF, written by hand.
    static const test::ScratchDir dir("child-reader-off");
    const std::string path = dir / "quad.off";
    std::ofstream(path) << "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
    Result<Mesh> isolated = readMeshAssimpIsolated(path), direct = readMeshAssimp(path);
    ASSERT_TRUE(direct.ok()) << direct.error().message();
    ASSERT_TRUE(isolated.ok()) << isolated.error().message();
    test::expectSameMesh(*isolated, *direct);
    EXPECT_EQ(isolated->triangleCount(), 2u);
}

} // namespace meso
