#include <meso/io/mesh/assimp_reader.h>
#include <meso/io/mesh/mesh_stream.h>
#include "support/mesh_compare.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <support/test_materials.h>

namespace meso {

namespace {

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

// The stream a reader hands a Mesh back in keeps every attribute (parts, materials, colours).
TEST(AssimpIsolation, TheMeshStreamKeepsEveryAttribute) {
    const Mesh mesh = twoTriangles();
    Result<Mesh> back = decodeMesh(encodeMesh(mesh), "two.bin");
    ASSERT_TRUE(back.ok()) << back.error().message();
    test::expectSameMesh(*back, mesh);
    const std::vector<char> bytes = encodeMesh(mesh);
    Result<Mesh> cut = decodeMesh(std::span<const char>(bytes).first(bytes.size() / 2), "two.bin");
    ASSERT_FALSE(cut.ok());
    EXPECT_EQ(cut.error().file, "two.bin");
}

// Assimp runs in meso's reader process, not in meso: a file it cannot read is that file's
// error, named as the caller named it, and the next file reads.
TEST(AssimpIsolation, AFileAssimpRefusesIsItsErrorAndTheNextReads) {
    static const test::ScratchDir dir("assimp-isolation");
    const std::string bad = dir / "bad.off", good = dir / "quad.off";
    std::ofstream(bad) << "OFF\n4 1 0\n0 0 0\n";
    std::ofstream(good) << "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
    Result<Mesh> refused = readMeshAssimpIsolated(bad);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error().kind, ErrorKind::kInput);
    EXPECT_EQ(refused.error().file, bad);
    Result<Mesh> missing = readMeshAssimpIsolated(dir / "no-such.off");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().kind, ErrorKind::kInput);
    Result<Mesh> next = readMeshAssimpIsolated(good);
    ASSERT_TRUE(next.ok()) << next.error().message();
    EXPECT_EQ(next->triangleCount(), 2u);
}

TEST(AssimpIsolation, TheReaderGivesTheInProcessMesh) {
    // An Assimp-only format: OFF, written by hand.
    static const test::ScratchDir dir("assimp-isolation-off");
    const std::string path = dir / "quad.off";
    std::ofstream(path) << "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
    Result<Mesh> isolated = readMeshAssimpIsolated(path), direct = readMeshAssimp(path);
    ASSERT_TRUE(direct.ok()) << direct.error().message();
    ASSERT_TRUE(isolated.ok()) << isolated.error().message();
    test::expectSameMesh(*isolated, *direct);
    EXPECT_EQ(isolated->triangleCount(), 2u);
}

} // namespace meso
