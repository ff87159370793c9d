#include <meso/io/mesh/stl_reader.h>

#include "support/mesh_compare.h"

#include <gtest/gtest.h>

#include <cstring>

namespace meso {

namespace {

Result<Mesh> parse(const std::string& bytes) {
    return parseStl(std::span<const char>(bytes.data(), bytes.size()), "test.stl");
}

const char* kAscii =
    "solid quad\n"
    "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n"
    "      vertex 1 1 0\n    endloop\n  endfacet\n"
    "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 1 0\n"
    "      vertex 0 1 0\n    endloop\n  endfacet\nendsolid quad\n";

std::string binaryStl(const std::string& header80) {
    std::string s = header80;
    s.resize(80, ' ');
    const uint32_t count = 2;
    s.append(reinterpret_cast<const char*>(&count), 4);
    const float facets[2][12] = {{0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 1, 0},
                                 {0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 1, 0}};
    for (const auto& f : facets) {
        s.append(reinterpret_cast<const char*>(f), sizeof f);
        s.append(2, '\0');
    }
    return s;
}

} // namespace

TEST(StlReader, AsciiGivesThreeVerticesPerFacet) {
    Result<Mesh> mesh = parse(kAscii);
    ASSERT_TRUE(mesh.ok()) << mesh.error().message();
    ASSERT_EQ(mesh->triangleCount(), 2u);
    ASSERT_EQ(mesh->vertexCount(), 6u);
    EXPECT_EQ(mesh->positions[5], glm::vec3(0, 1, 0));
    EXPECT_EQ(mesh->normals[4], glm::vec3(0, 0, 1));
}

TEST(StlReader, BinaryMatchesAsciiEvenWithASolidHeader) {
    Result<Mesh> ascii = parse(kAscii);
    ASSERT_TRUE(ascii.ok());
    for (const char* header : {"binary STL", "solid but binary, as many exporters write"}) {
        SCOPED_TRACE(header);
        Result<Mesh> binary = parse(binaryStl(header));
        ASSERT_TRUE(binary.ok()) << binary.error().message();
        test::expectSameMesh(*binary, *ascii);
    }
}

TEST(StlReader, ZeroFacetNormalsBecomeTheFacetsOwn) {
    std::string text = kAscii;
    for (size_t at; (at = text.find("normal 0 0 1")) != std::string::npos;)
        text.replace(at, 12, "normal 0 0 0");
    Result<Mesh> mesh = parse(text);
    ASSERT_TRUE(mesh.ok());
    ASSERT_TRUE(mesh->hasNormals());
    for (const glm::vec3& n : mesh->normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(StlReader, DamagedFilesAreNamedPrecisely) {
    const std::string good = binaryStl("x");
    std::string hugeCount = good;
    const uint32_t claimed = 4000000000u;
    std::memcpy(hugeCount.data() + 80, &claimed, 4);
    struct Case {
        std::string bytes;
        const char* problem;
    };
    const Case cases[] = {
        {"abc", "truncated STL: shorter than a binary header"},
        {good.substr(0, good.size() - 1), "binary STL size does not match its triangle count"},
        {hugeCount, "binary STL size does not match its triangle count"},
        {"solid x\nfacet normal 0 0\n", "bad facet normal"},
        {"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n", "bad vertex line"},
        {"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n",
         "truncated STL: a loop is not closed"},
        {"solid x\nendsolid x\n", "mesh has no triangles"},
        {"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex inf 1 0\n"
         "endloop\nendfacet\n",
         "NaN or infinite position"},
        {"solid x\nbogus\n", "unknown STL statement 'bogus'"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.problem);
        Result<Mesh> r = parse(c.bytes);
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().problem, c.problem);
        EXPECT_EQ(r.error().file, "test.stl");
    }
}

} // namespace meso
