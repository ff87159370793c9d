#include <meso/io/mesh/obj_reader.h>

#include <meso/core/parallel.h>
#include <meso/io/mesh/mesh_io.h>
#include <meso_support/io/tinyobj_reader.h>
#include "support/mesh_compare.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace meso {

namespace {

std::string write(const std::string& name, const std::string& text) {
    static const test::ScratchDir dir("obj-reader");
    const std::string path = dir / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

Result<Mesh> parse(const std::string& text, size_t chunkBytes = size_t(1) << 20) {
    ObjParseOptions options;
    options.readMaterialLibraries = false;
    options.chunkBytes = chunkBytes;
    return parseObj(std::span<const char>(text.data(), text.size()), "test.obj", options);
}

// A bumpy grid of side x side quads as OBJ text, several MiB for side 400: many chunks. Corners
// give position/UV/normal; every seventh row of faces uses negative indices, and a quad every
// so often is a pentagon with a repeated corner, so that fan triangulation is exercised.
std::string gridObj(int side) {
    std::ostringstream s;
    s.precision(7);
    for (int y = 0; y <= side; ++y)
        for (int x = 0; x <= side; ++x) {
            const double u = double(x) / side, v = double(y) / side;
            s << "v " << u << ' ' << v << ' ' << 0.05 * std::sin(9 * u) * std::cos(7 * v) << '\n'
              << "vt " << u << ' ' << v << '\n'
              << "vn " << -0.45 * std::cos(9 * u) << " 0.1 1\n";
        }
    int count = 0;
    for (int y = 0; y < side; ++y) {
        if (y % 50 == 0) s << "g row" << y / 50 << "\nusemtl m" << y % 3 << '\n';
        for (int x = 0; x < side; ++x) {
            const int a = y * (side + 1) + x + 1, b = a + 1, c = a + side + 2, d = a + side + 1;
            s << 'f';
            for (const int i : {a, b, c, d}) s << ' ' << i << '/' << i << '/' << i;
            if (++count % 97 == 0) s << ' ' << a << '/' << a << '/' << a;
            s << '\n';
        }
    }
    return s.str();
}

} // namespace

TEST(ObjReader, SameMeshAsTinyObjOnTheSample) {
    const std::string path = test::sourcePath("data/sample/sphere.obj");
    Result<Mesh> ours = readObj(path), reference = readObjTinyObj(path);
    ASSERT_TRUE(ours.ok()) << ours.error().message();
    ASSERT_TRUE(reference.ok());
    test::expectSameGeometry(*ours, *reference);
    EXPECT_FALSE(ours->hasParts());
    EXPECT_FALSE(ours->hasMaterials());
    EXPECT_TRUE(ours->colorSets.empty());
}

TEST(ObjReader, SameMeshAsTinyObjOnManyChunks) {
    const std::string path = write("grid.obj", gridObj(400));
    ASSERT_GT(std::filesystem::file_size(path), 8u << 20); // several chunks
    Result<Mesh> ours = readObj(path), reference = readObjTinyObj(path);
    ASSERT_TRUE(ours.ok()) << ours.error().message();
    ASSERT_TRUE(reference.ok());
    test::expectSameGeometry(*ours, *reference);
    EXPECT_EQ(ours->triangleCount(), 400u * 400u * 2u + 400u * 400u / 97u);
}

TEST(ObjReader, SameBytesAtAnyThreadCount) {
    const std::string path = write("grid-threads.obj", gridObj(300));
    Result<Mesh> all = readObj(path);
    ASSERT_TRUE(all.ok());
    for (const int threads : {1, 2, 3}) {
        SCOPED_TRACE(threads);
        const ThreadLimit limit(threads);
        Result<Mesh> again = readObj(path);
        ASSERT_TRUE(again.ok());
        test::expectSameMesh(*again, *all);
    }
}

TEST(ObjReader, SameMeshAtAnyChunkSize) {
    // Tiny chunks put relative indices, part and material statements and forward references
    // across chunk borders.
    const std::string text = gridObj(40) + "v 2 2 2\nf -1 1 2\nf 1 2 -1\n";
    Result<Mesh> whole = parse(text);
    ASSERT_TRUE(whole.ok()) << whole.error().message();
    for (const size_t chunk : {1, 7, 64, 1000}) {
        SCOPED_TRACE(chunk);
        Result<Mesh> pieces = parse(text, chunk);
        ASSERT_TRUE(pieces.ok()) << pieces.error().message();
        test::expectSameMesh(*pieces, *whole);
    }
    EXPECT_EQ(whole->partNames.size(), 1u);
    EXPECT_EQ(whole->materials.size(), 1u);
}

TEST(ObjReader, NegativeIndicesCountBackFromTheLastVertex) {
    Result<Mesh> relative = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 1 1 0\nf -3 -1 -2\n");
    Result<Mesh> absolute = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nv 1 1 0\nf 2 4 3\n");
    ASSERT_TRUE(relative.ok()) << relative.error().message();
    ASSERT_TRUE(absolute.ok());
    test::expectSameMesh(*relative, *absolute);
    EXPECT_EQ(relative->indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2}));
}

TEST(ObjReader, PolygonsOfAnySizeAreFans) {
    // 300 corners: more than tinyobjloader's 255-corner limit.
    std::string text;
    for (int i = 0; i < 300; ++i)
        text += "v " + std::to_string(std::cos(i * 0.02)) + " " +
                std::to_string(std::sin(i * 0.02)) + " 0\n";
    text += "f";
    for (int i = 1; i <= 300; ++i) text += " " + std::to_string(i);
    Result<Mesh> mesh = parse(text + "\n");
    ASSERT_TRUE(mesh.ok()) << mesh.error().message();
    ASSERT_EQ(mesh->triangleCount(), 298u);
    EXPECT_EQ(mesh->indices[3 * 297], 0u);
    EXPECT_EQ(mesh->indices[3 * 297 + 2], 299u);
}

TEST(ObjReader, CornersWithoutNormalsGetFaceNormals) {
    Result<Mesh> mesh = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\n"
                              "f 1//1 2//1 3//1\nf 2 4 3\n");
    ASSERT_TRUE(mesh.ok()) << mesh.error().message();
    ASSERT_EQ(mesh->vertexCount(), 6u);
    EXPECT_EQ(mesh->normals[3], glm::vec3(0, 0, 1)); // (2 without a normal), from its face
}

TEST(ObjReader, PartsAndMaterialsFollowTheStatements) {
    const std::string folder =
        std::filesystem::path(
            write("parts.mtl", "newmtl red\nKd 1 0 0\nd 0.5\nmap_Kd -s 1 1 1 textures/red.png\n"
                               "newmtl plain\nKd 0.2 0.4 0.6\n"))
            .parent_path()
            .string();
    const std::string path =
        write("parts.obj",
              "mtllib parts.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
              "f 1 2 3\no barrel\nusemtl red\nf 2 4 3\nf 1 2 4\ng grip\nusemtl plain\nf 1 2 3 4\n"
              "o barrel\nusemtl missing\nf 1 3 4\n");
    Result<Mesh> mesh = readObj(path);
    ASSERT_TRUE(mesh.ok()) << mesh.error().message();
    EXPECT_EQ(mesh->partNames, (std::vector<std::string>{"default", "barrel", "grip"}));
    EXPECT_EQ(mesh->trianglePart, (std::vector<uint32_t>{0, 1, 1, 2, 2, 1}));
    ASSERT_EQ(mesh->materials.size(), 4u);
    EXPECT_EQ(mesh->triangleMaterial, (std::vector<uint32_t>{0, 1, 1, 2, 2, 3}));
    EXPECT_EQ(mesh->materials[0].name, "default");
    EXPECT_EQ(mesh->materials[1].name, "red");
    EXPECT_EQ(mesh->materials[1].baseColorFactor, glm::vec4(1, 0, 0, 0.5f));
    EXPECT_EQ(mesh->materials[1].baseColorTexture.path, folder + "/textures/red.png");
    EXPECT_EQ(mesh->materials[2].baseColorFactor, glm::vec4(0.2f, 0.4f, 0.6f, 1.0f));
    EXPECT_EQ(mesh->materials[2].baseColorTexture.path, "");
    EXPECT_EQ(mesh->materials[3].name, "missing"); // named, not defined: the defaults
    EXPECT_EQ(mesh->materials[3].baseColorFactor, glm::vec4(1.0f));
}

TEST(ObjReader, VertexColoursFollowTheirPositions) {
    Result<Mesh> mesh = parse("v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0 0 0.5 1\nvt 0 0\nvt 1 1\n"
                              "f 1/1 2/1 3/1\nf 1/2 3/2 2/2\n");
    ASSERT_TRUE(mesh.ok()) << mesh.error().message();
    ASSERT_EQ(mesh->colorSets.size(), 1u);
    ASSERT_EQ(mesh->vertexCount(), 6u);
    const std::vector<glm::vec4>& c = mesh->colorSets[0];
    EXPECT_EQ(c[0], glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(c[1], glm::vec4(1, 1, 1, 1)); // no colour given: white
    EXPECT_EQ(c[2], glm::vec4(0, 0.5f, 1, 1));
    EXPECT_EQ(c[3], c[0]); // the same position through another UV
}

TEST(ObjReader, MalformedInputIsNamedWithItsLine) {
    struct Case {
        const char* text;
        const char* problem;
        const char* place;
    };
    const Case cases[] = {
        {"v 0 0\n", "vertex line has fewer than 3 coordinates", "line 1"},
        {"v 0 0 0\nvn 0 1\n", "normal line has fewer than 3 coordinates", "line 2"},
        {"v 0 0 0\nv 1 0 x\n", "bad number in position line", "line 2"},
        {"v 0 0 0\nv 1 0 1e999\n", "bad number in position line", "line 2"},
        {"v 0 0 0\nv nan 0 0\n", "NaN or infinite position", "line 2"},
        {"v 0 0 0\nvt inf 0\n", "NaN or infinite UV", "line 2"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "index 0 in face (OBJ counts from 1)", "line 4"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3x\n", "bad face corner", "line 4"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/a 2 3\n", "bad index in face", "line 4"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999\n", "face index too large", "line 4"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 -2 -1\n", "negative face index before the first vertex",
         ""},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "vertex index out of range", ""},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n", "normal or UV index out of range", ""},
        {"v 0 0 0\nv 1 0 0\nf 1 2\n", "mesh has no triangles", ""},
        {"", "mesh has no triangles", ""},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        Result<Mesh> r = parse(c.text);
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().problem, c.problem);
        EXPECT_EQ(r.error().place, c.place);
        EXPECT_EQ(r.error().file, "test.obj");
    }
}

TEST(ObjReader, LineNumbersCountAcrossChunks) {
    std::string text = gridObj(200);
    const size_t lines = size_t(std::count(text.begin(), text.end(), '\n'));
    text += "v 1 2\n";
    for (const size_t chunk : {size_t(100), size_t(1) << 20}) {
        Result<Mesh> r = parse(text, chunk);
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().place, "line " + std::to_string(lines + 1));
    }
}

TEST(ObjReader, CarriageReturnsAndCommentsAreIgnored) {
    Result<Mesh> mesh = parse("# a comment\r\nv 0 0 0\r\nv +1 0 0 \r\n  v 0 1 0\r\ns off\r\n"
                              "f 1 2 3\r\nl 1 2\r\n");
    ASSERT_TRUE(mesh.ok()) << mesh.error().message();
    EXPECT_EQ(mesh->positions[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(mesh->triangleCount(), 1u);
}

TEST(ObjReader, FacesOfPositionsAloneWeldOnAllCoresAsTheSerialWeld) {
    // The same faces twice: naming positions alone (welded on all cores) and naming a UV of
    // the same index at every corner (the serial weld, one vertex per position there too).
    // The vertices must come in the same first-use order and the indices be equal, across
    // chunks, with forward and negative references, quads, a two-sided face that makes no
    // triangle and positions no face uses.
    std::string plain, withUvs;
    const int side = 120;
    for (int y = 0; y <= side; ++y)
        for (int x = 0; x <= side; ++x) {
            const std::string v = "v " + std::to_string(x) + " " + std::to_string(y) + " " +
                                  std::to_string((x * y) % 7) + "\n";
            plain += v;
            withUvs += v + "vt 0.5 0.25\n";
        }
    const auto corner = [](int i, bool uv) {
        return uv ? std::to_string(i) + "/" + std::to_string(i) : std::to_string(i);
    };
    for (const bool uv : {false, true}) {
        std::string& text = uv ? withUvs : plain;
        text += "f " + corner(5, uv) + " " + corner(900, uv) + "\n"; // two sides: no triangle
        for (int y = side - 1; y >= 0; --y) // rows backwards: first uses far from file order
            for (int x = 0; x < side; ++x) {
                const int a = y * (side + 1) + x + 1, b = a + 1, c = a + side + 2, d = a + side + 1;
                if (x % 3 == 0)
                    text += "f " + corner(a, uv) + " " + corner(b, uv) + " " + corner(c, uv) + " " +
                            corner(d, uv) + "\n";
                else
                    text += "f " + corner(a, uv) + " " + corner(c, uv) + " " + corner(d, uv) +
                            "\nf " + corner(a, uv) + " " + corner(b, uv) + " " + corner(c, uv) +
                            "\n";
            }
        text += uv ? "v 9 9 9\nvt 0 0\nf -1/-1 1/1 2/2\n" : "v 9 9 9\nf -1 1 2\nv 8 8 8\n";
    }
    for (const size_t chunkBytes : {size_t(4096), size_t(1) << 20}) {
        for (const int threads : {1, 0}) {
            ThreadLimit limit(threads);
            Result<Mesh> parallel = parse(plain, chunkBytes);
            Result<Mesh> serial = parse(withUvs, chunkBytes);
            ASSERT_TRUE(parallel.ok()) << parallel.error().message();
            ASSERT_TRUE(serial.ok()) << serial.error().message();
            EXPECT_TRUE(test::sameBytes(parallel->positions, serial->positions, "positions"));
            EXPECT_TRUE(test::sameBytes(parallel->indices, serial->indices, "indices"));
            EXPECT_FALSE(parallel->hasUvs());
            // Corner 0 of the first triangle (the last row's first quad) is vertex 0, not
            // position 5 of the two-sided face before it; "v 8 8 8" is in no face.
            EXPECT_EQ(parallel->indices[0], 0u);
            EXPECT_EQ(parallel->positions[0], glm::vec3(0, float(side - 1), 0));
            EXPECT_EQ(parallel->vertexCount(), size_t(side + 1) * (side + 1) + 1);
        }
    }
}

TEST(ObjReader, ShortDecimalsReadAsFromCharsReadsThem) {
    // The fast path for plain decimals must give std::from_chars's double, then float, bit
    // for bit: random values in the forms exporters write, and the edges of the fast path
    // (15 and 16 digits, 22 and 23 after the point, exponents, no digits before the point).
    std::mt19937 random(11);
    std::uniform_real_distribution<double> value(-1000.0, 1000.0);
    std::vector<std::string> words = {"0",
                                      "-0",
                                      "1",
                                      "+2.5",
                                      ".5",
                                      "-.25",
                                      "5.",
                                      "123456789012345",
                                      "1234567890123456",
                                      "0.1234567890123456789012",
                                      "0.12345678901234567890123",
                                      "1e3",
                                      "-2.5E-3",
                                      "7.000000"};
    char buffer[64];
    for (int i = 0; i < 3000; ++i) {
        const double v = value(random);
        const char* formats[] = {"%.6f", "%.4f", "%.9f", "%.17g", "%.0f"};
        std::snprintf(buffer, sizeof buffer, formats[i % 5], v);
        words.push_back(buffer);
    }
    std::string text;
    for (const std::string& w : words) text += "v " + w + " 0 0\n";
    text += "f 1 2 3\n";
    Result<Mesh> mesh = parse(text);
    ASSERT_TRUE(mesh.ok()) << mesh.error().message();
    ASSERT_EQ(mesh->vertexCount(), 3u); // only the face's vertices are kept
    text.clear();
    // Every value once as the first corner of its own triangle.
    for (const std::string& w : words) text += "v " + w + " 0 0\n";
    for (size_t i = 0; i < words.size(); ++i) text += "f " + std::to_string(i + 1) + " 1 2\n";
    mesh = parse(text);
    ASSERT_TRUE(mesh.ok()) << mesh.error().message();
    for (size_t i = 0; i < words.size(); ++i) {
        const std::string& w = words[i];
        double expected = 0;
        const char* start = w[0] == '+' ? w.data() + 1 : w.data();
        std::from_chars(start, w.data() + w.size(), expected);
        EXPECT_EQ(mesh->positions[mesh->indices[3 * i]].x, float(expected)) << w;
    }
}

} // namespace meso
