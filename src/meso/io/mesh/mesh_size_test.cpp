#include <meso/io/mesh/mesh_size.h>

#include <meso/io/mesh/gltf_writer.h>
#include <meso_support/mesh/procedural.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace meso {

namespace {

std::string scratch(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "meso-mesh-size";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

// A binary PLY of a grid of n × n quads, as `sides`-gons (4: quads, 3: two triangles a quad).
std::string writeGridPly(const std::string& path, int n, int sides, bool normals) {
    const int vertices = (n + 1) * (n + 1);
    const int faces = sides == 4 ? n * n : 2 * n * n;
    std::string text =
        "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(vertices) +
        "\nproperty float x\nproperty float y\n" + "property float z\n" +
        (normals ? "property float nx\nproperty float ny\nproperty float nz\n" : "") +
        "element face " + std::to_string(faces) +
        "\nproperty list uchar int vertex_indices\nend_header\n";
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const float v[6] = {float(i), float(j), 0, 0, 0, 1};
            text.append(reinterpret_cast<const char*>(v), normals ? 24 : 12);
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
            const auto face = [&](std::initializer_list<int> corners) {
                text.push_back(char(corners.size()));
                for (int k : corners) text.append(reinterpret_cast<const char*>(&k), 4);
            };
            if (sides == 4)
                face({a, b, c, d});
            else
                face({a, b, c}), face({a, c, d});
        }
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

} // namespace

TEST(MeshSize, PlyCountsComeFromTheHeader) {
    const Result<MeshSize> s = peekMeshSize(writeGridPly(scratch("grid.ply"), 40, 3, true));
    ASSERT_TRUE(s) << s.error().message();
    EXPECT_TRUE(s->exact);
    EXPECT_EQ(s->vertices, 41u * 41u);
    EXPECT_EQ(s->triangles, 2u * 40u * 40u);
    EXPECT_TRUE(s->normals);
    EXPECT_FALSE(s->uvs);
}

TEST(MeshSize, PlyQuadsCountTwoTrianglesEach) {
    const Result<MeshSize> s = peekMeshSize(writeGridPly(scratch("quads.ply"), 30, 4, false));
    ASSERT_TRUE(s) << s.error().message();
    EXPECT_EQ(s->triangles, 2u * 30u * 30u);
    EXPECT_FALSE(s->normals);
}

TEST(MeshSize, ObjEstimateFromWindowsIsWithinTenPercent) {
    // 300 × 300 quads (180,000 triangles, about 6 MB): vertices first, then faces, so the
    // windows must see both halves of the file.
    const int n = 300;
    const std::string path = scratch("grid.obj");
    {
        std::ofstream f(path, std::ios::binary);
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) f << "v " << i * 0.01 << ' ' << j * 0.01 << " 0\n";
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const int a = j * (n + 1) + i + 1, b = a + 1, c = a + n + 2, d = a + n + 1;
                f << "f " << a << ' ' << b << ' ' << c << ' ' << d << '\n';
            }
    }
    const Result<MeshSize> s = peekMeshSize(path);
    ASSERT_TRUE(s) << s.error().message();
    EXPECT_FALSE(s->exact);
    // The windows see lines of one length or another (short coordinates at the grid's start):
    // a sample, not a count.
    EXPECT_NEAR(double(s->triangles), 2.0 * n * n, 0.1 * 2.0 * n * n);
    EXPECT_NEAR(double(s->vertices), double((n + 1) * (n + 1)), 0.1 * (n + 1) * (n + 1));
}

TEST(MeshSize, GlbCountsComeFromItsAccessors) {
    const Mesh sphere = makeUvSphere(12, 24);
    const std::string path = scratch("sphere.glb");
    ASSERT_TRUE(writeGltf(path, sphere, {}));
    const Result<MeshSize> s = peekMeshSize(path);
    ASSERT_TRUE(s) << s.error().message();
    EXPECT_TRUE(s->exact);
    EXPECT_EQ(s->triangles, sphere.triangleCount());
    EXPECT_EQ(s->vertices, sphere.vertexCount());
    EXPECT_TRUE(s->uvs);
}

TEST(MeshSize, BadHeadersAreInputErrorsNamingTheFile) {
    const std::string ply = scratch("bad.ply");
    std::ofstream(ply, std::ios::binary) << "ply\nformat banana 1.0\nend_header\n";
    Result<MeshSize> s = peekMeshSize(ply);
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().file, ply);
    const std::string glb = scratch("bad.glb");
    std::ofstream(glb, std::ios::binary) << "not a glb at all, just text";
    s = peekMeshSize(glb);
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().kind, ErrorKind::kInput);
    EXPECT_FALSE(peekMeshSize(scratch("missing.obj")));
}

} // namespace meso
