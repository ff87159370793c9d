// Rendering on the headless context (llvmpipe in CI) against analytic answers: each technique
// compared with a CPU evaluation of the same lighting per pixel, or with the technique the
// theory says it must equal.
#include <meso/io/image/image_io.h>
#include <meso_support/render/cpu_shading.h>
#include <meso/render/offscreen.h>
#include <meso/render/scene_renderer.h>
#include <meso/render/technique_registry.h>
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace meso::render {
namespace {

using namespace meso::render::test;

constexpr int kSize = 160;

// Share of pixels brighter than sRGB code 40 in green: guards comparisons against two black
// images agreeing.
double litShare(const Image& image) {
    size_t lit = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) lit += srgbCode(image, x, y, 1) > 40;
    return double(lit) / double(image.pixelCount());
}

Image renderWith(const LoadedScene& scene, const std::string& technique,
                 const std::map<std::string, float>& parameters = {}) {
    Result<std::unique_ptr<Technique>> t = createTechnique(technique);
    EXPECT_TRUE(t.ok());
    Result<TechniqueBlock> values = techniqueValues((*t)->info(), parameters);
    EXPECT_TRUE(values.ok());
    Result<OffscreenResult> r = renderOffscreen(scene, **t, *values);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
    if (!r.ok()) return Image(scene.description.width, scene.description.height, 3);
    dumpForLooking(r->image, technique);
    return r->image;
}

Camera orbit(float yaw, float pitch, float distance) {
    Camera c;
    c.yawDegrees = yaw, c.pitchDegrees = pitch, c.distance = distance;
    return c;
}

// The scene's blocks as the renderer builds them.
FrameBlock frameOf(const LoadedScene& s) {
    return makeFrameBlock(initialFrameSettings(s), s.description.width, s.description.height);
}

// Per-pixel Blinn-Phong in camera space, as phong's shaders compute it.
Image phongOnCpu(const LoadedScene& s) {
    const FrameBlock f = frameOf(s);
    const MaterialBlock m = makeMaterialBlock(s.description.material);
    return rasterizeCpu(
        s.mesh, f, s.description.width, s.description.height, [&](const Fragment& fr) {
            const glm::vec3 pc = glm::vec3(f.modelView * glm::vec4(fr.position, 1));
            const glm::vec3 n = glm::normalize(glm::mat3(f.normalModelView) * fr.normal);
            const glm::vec3 toLight = glm::vec3(f.view * f.lightWorld) - pc;
            const float d = glm::length(toLight);
            return shadeCpu(n, toLight / d, glm::normalize(-pc), glm::vec3(m.albedo), 1.0f, d, f,
                            m);
        });
}

LoadedScene sphereScene(int segments, int rings) {
    return makeScene(makeYUpUvSphere(segments, rings), kSize, kSize, orbit(20, 15, 3.2f),
                     {-2.0f, 3.0f, 4.0f});
}

TEST(RenderPhong, MatchesCpuEvaluationPerPixel) {
    const LoadedScene s = sphereScene(48, 24);
    const Image gpu = renderWith(s, "phong");
    const Image cpu = phongOnCpu(s);
    dumpForLooking(cpu, "cpu");
    EXPECT_GT(litShare(gpu), 0.2);
    EXPECT_GE(shareWithin(gpu, cpu, 2), 0.99);
}

TEST(RenderPhong, RepeatsExactly) {
    const LoadedScene s = sphereScene(24, 12);
    EXPECT_EQ(renderWith(s, "phong"), renderWith(s, "phong"));
}

TEST(RenderPhongFragment, EqualsPhong) {
    const LoadedScene s = sphereScene(32, 16);
    EXPECT_GE(shareWithin(renderWith(s, "phong-fragment"), renderWith(s, "phong"), 1), 0.999);
}

// Two triangles, eye and light straight above the centre: the highlight sits in the middle
// of the quad, far from every vertex. Phong shows it; Gouraud, which lights only the vertices,
// cannot.
TEST(RenderGouraud, MissesHighlightInsideLargeTriangle) {
    Camera c;
    c.lookAt = true, c.eye = {0, 0, 1.5f}, c.target = {0, 0, 0}, c.up = {0, 1, 0};
    LoadedScene s = makeScene(makeCentredPlane(1, 2.0f), kSize, kSize, c, {0, 0, 1.5f});
    s.description.material.shininess = 64;
    const Image phong = renderWith(s, "phong");
    const Image gouraud = renderWith(s, "gouraud");
    const int mid = kSize / 2;
    EXPECT_GT(srgbCode(phong, mid, mid, 1), 250);
    EXPECT_LT(srgbCode(gouraud, mid, mid, 1), srgbCode(phong, mid, mid, 1) - 40);
}

TEST(RenderGouraud, AgreesWithPhongOnFineDiffuseSphere) {
    LoadedScene s = sphereScene(256, 128);
    s.description.material.specular = glm::vec3(0);
    EXPECT_GE(shareWithin(renderWith(s, "gouraud"), renderWith(s, "phong"), 2), 0.99);
}

} // namespace
} // namespace meso::render
