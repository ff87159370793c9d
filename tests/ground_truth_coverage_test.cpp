// ground-truth on any mesh and map size: the tessellated height field covers the base mesh's
// whole outline, on a 32 × 32-quad plane with a 1024² map (per-texel factors far beyond GL's
// 64 before the pre-split) and on a sphere with a 512² map, rendered on EGL (llvmpipe in CI).
#include <meso/displace/ground_truth_mesh.h>
#include <meso_support/mesh/procedural.h>
#include <meso/render/offscreen.h>
#include <meso/render/technique_registry.h>
#include <meso_support/displace/test_height_maps.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace meso {
namespace {

using render::LoadedScene;

const glm::vec3 kBackground{7.0f, 0.0f, 7.0f}; // no shaded colour is this

LoadedScene scene(Mesh mesh, const Image& height, glm::vec3 eye, int size) {
    LoadedScene s;
    s.mesh = std::move(mesh);
    s.radius = 1.0f;
    s.maps[int(render::MapSlot::kHeight)] = height;
    render::SceneDescription& d = s.description;
    d.width = d.height = size;
    d.camera.lookAt = true;
    d.camera.eye = eye;
    d.camera.target = glm::vec3(0.0f);
    d.camera.up = glm::vec3(0, 1, 0);
    d.background = kBackground;
    d.light.placed = true;
    d.light.positionWorld = glm::vec3(1.0f, 2.0f, 3.0f);
    d.material.heightScale = 0.01f;
    return s;
}

Image render(const LoadedScene& s, const std::string& technique,
             std::vector<std::string>* report = nullptr) {
    auto t = render::createTechnique(technique);
    EXPECT_TRUE(t.ok());
    if (!t.ok()) return {};
    auto values = render::techniqueValues((*t)->info(), {});
    auto r = render::renderOffscreen(s, **t, *values);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
    if (!r.ok()) return {};
    if (report) *report = (*t)->report();
    return r->image;
}

bool drawn(const Image& image, int x, int y) {
    const float* p = image.pixel(x, y);
    return !(p[0] == kBackground.x && p[1] == kBackground.y && p[2] == kBackground.z);
}

// The share of the base mesh's outline (its pixels under phong, less a 2-pixel rim where the
// displaced surface may sit a little inside) that ground truth draws.
double coverage(const Image& base, const Image& truth) {
    size_t inside = 0, covered = 0;
    for (int y = 2; y + 2 < base.height(); ++y)
        for (int x = 2; x + 2 < base.width(); ++x) {
            bool interior = true;
            for (int dy = -2; dy <= 2 && interior; ++dy)
                for (int dx = -2; dx <= 2 && interior; ++dx) interior = drawn(base, x + dx, y + dy);
            if (!interior) continue;
            ++inside;
            covered += drawn(truth, x, y);
        }
    return inside ? double(covered) / double(inside) : 0.0;
}

bool haveGl() { return render::headlessContext(render::GlProfile::kCore45).ok(); }

// Mesa's tessellator grows its vertex buffers with realloc, which ASan turns into a copy per
// step: these millions of vertices take over 15 minutes there. meso's own share of that work
// (the patch split) is small, and the plain suite runs it.
bool sanitized() { return std::getenv("MESO_SANITIZED") != nullptr; }

TEST(GroundTruthCoverage, PlaneOf32x32QuadsWithA1024Map) {
    if (!haveGl()) GTEST_SKIP() << "no OpenGL 4.5";
    if (sanitized()) GTEST_SKIP() << "Mesa's tessellator under ASan is quadratic";
    const LoadedScene s =
        scene(makeBaseMesh(planeSurface(1.0f), 32), makeTestHeightMap(TestHeightMap::kBricks, 1024),
              glm::vec3(0.1f, 0.2f, 1.5f), 160);
    std::vector<std::string> report;
    const Image truth = render(s, "ground-truth", &report);
    const Image base = render(s, "phong");
    EXPECT_GE(coverage(base, truth), 0.999);
    ASSERT_EQ(report.size(), 1u);
    EXPECT_NE(report[0].find("patches (12x12 per base triangle)"), std::string::npos) << report[0];
}

TEST(GroundTruthCoverage, SphereWithA512Map) {
    if (!haveGl()) GTEST_SKIP() << "no OpenGL 4.5";
    if (sanitized()) GTEST_SKIP() << "Mesa's tessellator under ASan is quadratic";
    const LoadedScene s =
        scene(makeYUpUvSphere(32, 16, 0.5f), makeTestHeightMap(TestHeightMap::kSmoothBumps, 512),
              glm::vec3(0.3f, 0.4f, 1.6f), 160);
    const Image truth = render(s, "ground-truth");
    const Image base = render(s, "phong");
    EXPECT_GE(coverage(base, truth), 0.999);
}

TEST(GroundTruthCoverage, RefusesPastItsDocumentedSize) {
    if (!haveGl()) GTEST_SKIP() << "no OpenGL 4.5";
    // 64 repeats of a 1024² map across one quad: about 17 billion vertices.
    Mesh mesh = makeBaseMesh(planeSurface(1.0f), 1, 64);
    LoadedScene s = scene(std::move(mesh), makeTestHeightMap(TestHeightMap::kBricks, 1024),
                          glm::vec3(0, 0, 1.5f), 16);
    auto t = render::createTechnique("ground-truth");
    auto values = render::techniqueValues((*t)->info(), {});
    auto r = render::renderOffscreen(s, **t, *values);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind, ErrorKind::kInput);
    EXPECT_NE(r.error().problem.find("million vertices (at most 134 million)"), std::string::npos)
        << r.error().problem;
}

} // namespace
} // namespace meso
