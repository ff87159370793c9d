#include <meso/io/mesh/ply_reader.h>

#include "support/mesh_compare.h"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace meso {

namespace {

Result<Mesh> parse(const std::string& bytes) {
    return parsePly(std::span<const char>(bytes.data(), bytes.size()), "test.ply");
}

const char* kHeader = "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                      "property float nx\nproperty float ny\nproperty float nz\n"
                      "property float s\nproperty float t\n"
                      "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                      "element face 2\nproperty list uchar int vertex_indices\n"
                      "property int flags\nend_header\n";

// A unit quad as one triangle and one quad-split... a triangle and a quad (fan of 2).
const float kVertices[4][8] = {{0, 0, 0, 0, 0, 1, 0, 0},
                               {1, 0, 0, 0, 0, 1, 1, 0},
                               {1, 1, 0, 0, 0, 1, 1, 1},
                               {0, 1, 0, 0, 0, 1, 0, 1}};
const unsigned char kColors[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {51, 102, 153}};

std::string asciiPly() {
    std::string s = std::string("ply\nformat ascii 1.0\ncomment made by hand\n") + kHeader;
    for (int v = 0; v < 4; ++v) {
        for (const float x : kVertices[v]) s += std::to_string(x) + " ";
        for (const unsigned char c : kColors[v]) s += std::to_string(int(c)) + " ";
        s += "\n";
    }
    return s + "3 0 1 2 7\n4 0 1 2 3 7\n";
}

template <class T>
void put(std::string& s, T value, bool bigEndian) {
    char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    if (bigEndian != (std::endian::native == std::endian::big))
        for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    s.append(b, sizeof(T));
}

std::string binaryPly(bool bigEndian) {
    std::string s = std::string("ply\nformat ") +
                    (bigEndian ? "binary_big_endian" : "binary_little_endian") + " 1.0\n" + kHeader;
    for (int v = 0; v < 4; ++v) {
        for (const float x : kVertices[v]) put(s, x, bigEndian);
        for (const unsigned char c : kColors[v]) put(s, c, bigEndian);
    }
    put(s, uint8_t(3), bigEndian);
    for (const int i : {0, 1, 2}) put(s, int32_t(i), bigEndian);
    put(s, int32_t(7), bigEndian);
    put(s, uint8_t(4), bigEndian);
    for (const int i : {0, 1, 2, 3}) put(s, int32_t(i), bigEndian);
    put(s, int32_t(7), bigEndian);
    return s;
}

} // namespace

TEST(PlyReader, AsciiKeepsVerticesFacesAndAttributes) {
    Result<Mesh> mesh = parse(asciiPly());
    ASSERT_TRUE(mesh.ok()) << mesh.error().message();
    ASSERT_EQ(mesh->vertexCount(), 4u);
    EXPECT_EQ(mesh->indices, (std::vector<uint32_t>{0, 1, 2, 0, 1, 2, 0, 2, 3}));
    EXPECT_EQ(mesh->positions[2], glm::vec3(1, 1, 0));
    EXPECT_EQ(mesh->normals[3], glm::vec3(0, 0, 1));
    ASSERT_EQ(mesh->uvSets.size(), 1u);
    EXPECT_EQ(mesh->uvSets[0][1], glm::vec2(1, 0));
    ASSERT_EQ(mesh->colorSets.size(), 1u);
    EXPECT_EQ(mesh->colorSets[0][0], glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(mesh->colorSets[0][3], glm::vec4(0.2f, 0.4f, 0.6f, 1.0f));
}

TEST(PlyReader, BothBinaryByteOrdersGiveTheAsciiMesh) {
    Result<Mesh> ascii = parse(asciiPly());
    ASSERT_TRUE(ascii.ok());
    for (const bool bigEndian : {false, true}) {
        SCOPED_TRACE(bigEndian);
        Result<Mesh> binary = parse(binaryPly(bigEndian));
        ASSERT_TRUE(binary.ok()) << binary.error().message();
        test::expectSameMesh(*binary, *ascii);
    }
}

TEST(PlyReader, OtherUvNamesAndTypesAreRead) {
    Result<Mesh> mesh =
        parse("ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\n"
              "property double y\nproperty double z\nproperty float texture_u\n"
              "property float texture_v\nproperty ushort red\nproperty ushort green\n"
              "property ushort blue\nproperty ushort alpha\n"
              "element face 1\nproperty list uint ushort vertex_index\nend_header\n"
              "0 0 0 0.25 0.5 65535 0 0 0\n1 0 0 1 0 0 65535 0 65535\n"
              "0 1 0 0 1 0 0 65535 65535\n3 0 1 2\n");
    ASSERT_TRUE(mesh.ok()) << mesh.error().message();
    EXPECT_EQ(mesh->uvSets[0][0], glm::vec2(0.25f, 0.5f));
    EXPECT_EQ(mesh->colorSets[0][0], glm::vec4(1, 0, 0, 0));
    EXPECT_FALSE(mesh->hasNormals());
}

TEST(PlyReader, DamagedFilesAreNamedPrecisely) {
    const std::string good = binaryPly(false);
    std::string hugeCount = good;
    hugeCount.replace(hugeCount.find("element vertex 4"), 16, "element vertex 4000000000");
    std::string hugeFaces = good;
    hugeFaces.replace(hugeFaces.find("element face 2"), 14, "element face 4294967295");
    std::string badIndex = asciiPly();
    badIndex.replace(badIndex.find("3 0 1 2 7"), 9, "3 0 1 9 7");
    std::string longList = asciiPly();
    longList.replace(longList.find("3 0 1 2 7"), 9, "200 0 1 2");
    struct Case {
        std::string bytes;
        const char* problem;
    };
    const Case cases[] = {
        {"plx\n", "not a PLY file"},
        {"ply\nformat ascii 1.0\nelement vertex 1\n", "PLY header has no end_header line"},
        {"ply\nformat binary_middle_endian 1.0\nend_header\n",
         "unknown PLY format 'binary_middle_endian'"},
        {"ply\nelement vertex 1\nproperty float x\nend_header\n",
         "PLY header without a format line"},
        {"ply\nformat ascii 1.0\nproperty float x\nend_header\n", "property before any element"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n",
         "unknown property type 'quad'"},
        {"ply\nformat ascii 1.0\nelement vertex -1\nend_header\n", "bad element line"},
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float "
         "y\nend_header\n0 0\n1 0\n0 1\n",
         "vertex element without x, y and z"},
        {hugeCount, "element count exceeds the file's size"},
        // Found by fuzz_ply: fixed-size binary records one byte short of their count.
        {"ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\n"
         "property float y\nproperty float z\nend_header\n" +
             std::string(23, '\0'),
         "element count exceeds the file's size"},
        {hugeFaces, "element count exceeds the file's size"},
        {good.substr(0, good.size() - 3), "truncated or bad value"},
        {badIndex, "vertex index out of range"},
        {longList, "list longer than the rest of the file"},
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty "
         "float z\n"
         "end_header\n0 0 0\n1 0 0\n0 1 0\n",
         "mesh has no triangles"},
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty "
         "float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 nan 0\n0 1 "
         "0\n3 0 1 2\n",
         "NaN or infinite position"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.problem);
        Result<Mesh> r = parse(c.bytes);
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().problem, c.problem);
        EXPECT_EQ(r.error().file, "test.ply");
    }
}

// A strip of `quads` unit quads as binary PLY faces: all triangles (two per quad), or with the
// last quad as one 4-sided face, so that the reader's parallel path and its ordered path see
// the same mesh.
std::string stripPly(int quads, bool lastAsQuad, bool bigEndian) {
    const int faces = 2 * quads - (lastAsQuad ? 1 : 0);
    std::string s =
        std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
        " 1.0\nelement vertex " + std::to_string(2 * quads + 2) +
        "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
        std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
    for (int i = 0; i <= quads; ++i)
        for (int j = 0; j < 2; ++j)
            for (const float x : {float(i), float(j), 0.0f}) put(s, x, bigEndian);
    for (int q = 0; q < quads; ++q) {
        const int a = 2 * q, b = a + 2, c = a + 3, d = a + 1;
        if (lastAsQuad && q + 1 == quads) {
            put(s, uint8_t(4), bigEndian);
            for (const int i : {a, b, c, d}) put(s, int32_t(i), bigEndian);
            continue;
        }
        for (const std::array<int, 3>& t : {std::to_array({a, b, c}), std::to_array({a, c, d})}) {
            put(s, uint8_t(3), bigEndian);
            for (const int i : t) put(s, int32_t(i), bigEndian);
        }
    }
    return s;
}

TEST(PlyReader, TriangleRecordsReadInParallelGiveTheOrderedReadersMesh) {
    // 100,000 quads: several of the parallel path's blocks of 65,536 faces.
    for (const bool bigEndian : {false, true}) {
        SCOPED_TRACE(bigEndian ? "big endian" : "little endian");
        Result<Mesh> parallel = parse(stripPly(100000, false, bigEndian));
        Result<Mesh> ordered = parse(stripPly(100000, true, bigEndian));
        ASSERT_TRUE(parallel.ok()) << parallel.error().message();
        ASSERT_TRUE(ordered.ok()) << ordered.error().message();
        EXPECT_EQ(parallel->indices, ordered->indices); // the quad's fan is (a, b, c), (a, c, d)
        EXPECT_EQ(parallel->triangleCount(), 200000u);
        EXPECT_EQ(parallel->indices[3 * 199999 + 2], 2u * 99999u + 1u);
    }
}

TEST(PlyReader, TriangleRecordsWithADamagedCountOrIndexAreNamed) {
    std::string shortCount = stripPly(1000, false, false);
    // The last record's count byte says 4: the ordered reader finds the list too long.
    shortCount[shortCount.size() - 13] = 4;
    Result<Mesh> r = parse(shortCount);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().problem, "truncated or bad list item");
    EXPECT_EQ(r.error().place, "face 1999");
    std::string negative = stripPly(1000, false, false);
    negative[negative.size() - 1] = char(0x80); // the last index's high byte: negative
    r = parse(negative);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().problem, "bad vertex index");
    std::string outOfRange = stripPly(1000, false, false);
    outOfRange[outOfRange.size() - 2] = 1; // the last index + 65536
    r = parse(outOfRange);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().problem, "vertex index out of range");
}

namespace {

// `vertices` records of x y z [extra] [nx ny nz s t] as floats (extra: a property meso skips,
// between the position and the rest), then a fan of triangles over them.
std::string floatRecordPly(size_t vertices, bool extra, bool attributes, bool bigEndian) {
    std::string s = std::string("ply\nformat ") +
                    (bigEndian ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement vertex " + std::to_string(vertices) +
                    "\nproperty float x\nproperty float y\nproperty float z\n";
    if (extra) s += "property float confidence\n";
    if (attributes)
        s += "property float nx\nproperty float ny\nproperty float nz\nproperty float s\n"
             "property float t\n";
    s += "element face " + std::to_string(vertices - 2) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
    for (size_t v = 0; v < vertices; ++v) {
        const float x = float(v) * 0.001f;
        put(s, x, bigEndian), put(s, std::sin(x), bigEndian), put(s, 1.0f / (1.0f + x), bigEndian);
        if (extra) put(s, -x, bigEndian);
        if (attributes)
            for (const float a : {0.6f, 0.0f, 0.8f, x, 1.0f - x}) put(s, a, bigEndian);
    }
    for (size_t f = 0; f + 2 < vertices; ++f) {
        put(s, uint8_t(3), bigEndian);
        for (const size_t i : {size_t(0), f + 1, f + 2}) put(s, int32_t(i), bigEndian);
    }
    return s;
}

} // namespace

TEST(PlyReader, FloatRecordsReadStraightGiveTheConvertingReadersMesh) {
    // Little-endian float records take the straight strided path (a plain copy for x y z
    // alone); big-endian ones the converting path through doubles. 200,000 vertices: several
    // of the straight path's blocks. The meshes must agree byte for byte.
    for (const bool extra : {false, true})
        for (const bool attributes : {false, true}) {
            SCOPED_TRACE(::testing::Message()
                         << "extra " << extra << ", attributes " << attributes);
            Result<Mesh> straight = parse(floatRecordPly(200000, extra, attributes, false));
            Result<Mesh> converted = parse(floatRecordPly(200000, extra, attributes, true));
            ASSERT_TRUE(straight.ok()) << straight.error().message();
            ASSERT_TRUE(converted.ok()) << converted.error().message();
            test::expectSameMesh(*straight, *converted);
            EXPECT_EQ(straight->vertexCount(), 200000u);
            EXPECT_EQ(straight->hasNormals(), attributes);
            const float x = float(12345) * 0.001f, u = float(7) * 0.001f;
            EXPECT_EQ(straight->positions[12345], glm::vec3(x, std::sin(x), 1.0f / (1.0f + x)));
            if (attributes) {
                EXPECT_EQ(straight->uvSets[0][7], glm::vec2(u, 1.0f - u));
            }
        }
}

TEST(PlyReader, FloatRecordsWithANonFinitePositionAreNamed) {
    std::string bytes = floatRecordPly(1000, false, false, false);
    const size_t header = bytes.find("end_header\n") + 11;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(&bytes[header + 12 * 777 + 4], &nan, 4); // vertex 777's y
    Result<Mesh> r = parse(bytes);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().problem, "NaN or infinite position");
    EXPECT_EQ(r.error().place, "vertex 777");
}

} // namespace meso
