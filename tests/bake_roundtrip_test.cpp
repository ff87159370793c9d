// The bake round trip: the low mesh rendered through meso's normal-mapping shader with the map
// baked from the high mesh looks like the high mesh rendered with per-pixel (phong) lighting
// from the same camera and light. Runs on EGL/llvmpipe through `meso render`.
#include "support/test_support.h"

#include "support/bake_test_meshes.h"
#include <meso/io/image/image_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace meso::test {
namespace {

void writeObjWithNormals(const std::string& path, const Mesh& mesh) {
    std::ofstream out(path);
    out.precision(9);
    for (const glm::vec3& p : mesh.positions)
        out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const glm::vec3& n : mesh.normals) out << "vn " << n.x << ' ' << n.y << ' ' << n.z << '\n';
    for (const glm::vec2& t : mesh.uvSets[0]) out << "vt " << t.x << ' ' << t.y << '\n';
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        out << 'f';
        for (int k = 0; k < 3; ++k) {
            const uint32_t i = mesh.indices[3 * t + size_t(k)] + 1;
            out << ' ' << i << '/' << i << '/' << i;
        }
        out << '\n';
    }
}

// A sphere with bumps: r = 1 + 0.03 sin(6 longitude) sin(5 latitude), normals from the mesh.
Mesh bumpySphere(int segments, int rings) {
    Mesh mesh = makeUvSphere(segments, rings, 1.0f);
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        const glm::vec2 uv = mesh.uvSets[0][v];
        const float pi = 3.14159265f;
        mesh.positions[v] *= 1.0f + 0.03f * std::sin(12 * pi * uv.x) * std::sin(5 * pi * uv.y);
    }
    mesh.normals = computeVertexNormals(mesh);
    return mesh;
}

TEST(BakeRoundTrip, NormalMappedLowMeshLooksLikeTheHighMesh) {
    ScratchDir dir("bake_roundtrip");
    writeObjWithNormals(dir / "low.obj", makeUvSphere(64, 32, 1.0f));
    const bool sanitized = std::getenv("MESO_SANITIZED") != nullptr; // ASan: a lighter high mesh
    writeObjWithNormals(dir / "high.obj",
                        sanitized ? bumpySphere(256, 128) : bumpySphere(512, 256));
    const CommandResult bake = runMeso(
        "bake --high '" + (dir / "high.obj") + "' --low '" + (dir / "low.obj") +
        "' --extrude 0.06 --size 512 --padding full --bits 16 -o '" + (dir / "n.png") + "' -q");
    ASSERT_EQ(bake.exitCode, 0) << bake.err;
    const std::string camera =
        " --size 160x160 --target 0,0,0 --distance 3.2 --yaw 35 --pitch 20 --light 3,4,5 -q";
    const CommandResult low =
        runMeso("render --mesh '" + (dir / "low.obj") + "' --normal '" + (dir / "n.png") +
                "' -t normal -o '" + (dir / "low.png") + "'" + camera);
    if (low.exitCode == 5) GTEST_SKIP() << "no OpenGL 4.5: " << low.err;
    ASSERT_EQ(low.exitCode, 0) << low.err;
    const CommandResult high = runMeso("render --mesh '" + (dir / "high.obj") + "' -t phong -o '" +
                                       (dir / "high.png") + "'" + camera);
    ASSERT_EQ(high.exitCode, 0) << high.err;
    const CommandResult flat = runMeso("render --mesh '" + (dir / "low.obj") + "' -t phong -o '" +
                                       (dir / "flat.png") + "'" + camera);
    ASSERT_EQ(flat.exitCode, 0) << flat.err;
    if (const char* dump = std::getenv("MESO_TEST_DUMP")) // keep the images for a look
        for (const char* name : {"low.png", "high.png", "flat.png", "n.png"})
            std::filesystem::copy_file(dir / name, std::string(dump) + "/bake_roundtrip_" + name,
                                       std::filesystem::copy_options::overwrite_existing);
    Result<LoadedImage> a = readImage(dir / "low.png"), b = readImage(dir / "high.png"),
                        c = readImage(dir / "flat.png");
    ASSERT_TRUE(a.ok() && b.ok() && c.ok());
    // Mean absolute difference of the 8-bit sRGB codes over the pixels where all three images
    // show the sphere with a 3-pixel margin: the high mesh's silhouette carries its bumps
    // (0.03 mesh units), which no normal map can move.
    const Image &A = a->image, &B = b->image, &C = c->image;
    auto lit = [&](int x, int y) {
        for (int dy = -3; dy <= 3; ++dy)
            for (int dx = -3; dx <= 3; ++dx) {
                const int u = std::clamp(x + dx, 0, A.width() - 1);
                const int v = std::clamp(y + dy, 0, A.height() - 1);
                for (const Image* image : {&A, &B, &C})
                    if (image->at(u, v, 0) + image->at(u, v, 1) + image->at(u, v, 2) == 0)
                        return false;
            }
        return true;
    };
    auto meanCodes = [&](const Image& x, const Image& y) {
        double sum = 0;
        size_t count = 0;
        for (int v = 0; v < x.height(); ++v)
            for (int u = 0; u < x.width(); ++u) {
                if (!lit(u, v)) continue;
                for (int ch = 0; ch < 3; ++ch)
                    sum += std::abs(x.at(u, v, ch) - y.at(u, v, ch)) * 255.0;
                count += 3;
            }
        EXPECT_GT(count, size_t(3 * x.width() * x.height() / 3));
        return sum / double(count);
    };
    const double mapped = meanCodes(a->image, b->image), unmapped = meanCodes(c->image, b->image);
    std::printf("round trip: mean |low+map - high| %.2f codes, |low - high| %.2f codes\n", mapped,
                unmapped);
    EXPECT_LT(mapped, 2.0) << "normal-mapped low vs high";
    // The map carries the bumps: without it the low mesh differs several times more.
    EXPECT_LT(mapped * 3, unmapped) << "mapped " << mapped << ", unmapped " << unmapped;
}

} // namespace
} // namespace meso::test
