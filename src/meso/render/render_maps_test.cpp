// Map techniques against each other and against analytic answers: normal mapping with a flat
// map is phong; per-vertex tangent-space lighting (normal-tangent-light) equals the per-pixel
// MikkTSpace TBN (normal) and the ARB programs (arb-legacy); bump mapping equals normal mapping
// with the normal map made from the same heights; a plane lit through a known normal map equals the
// CPU evaluation of the analytic perturbed normals.
#include <meso/io/image/image_io.h>
#include <meso/maps/height_to_normal.h>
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
constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

Image renderWith(const LoadedScene& scene, const std::string& technique) {
    Result<std::unique_ptr<Technique>> t = createTechnique(technique);
    EXPECT_TRUE(t.ok());
    Result<OffscreenResult> r = renderOffscreen(scene, **t, *techniqueValues((*t)->info(), {}));
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
    if (!r.ok()) return Image(scene.description.width, scene.description.height, 3);
    dumpForLooking(r->image, technique);
    return r->image;
}

// The test height field: h = 1/2 + 1/2 sin(2π f u) sin(2π f v), f periods per UV unit.
struct Waves {
    float f = 2.0f;
    float height(glm::vec2 uv) const {
        return 0.5f + 0.5f * std::sin(kTwoPi * f * uv.x) * std::sin(kTwoPi * f * uv.y);
    }
    glm::vec2 gradient(glm::vec2 uv) const { // (dh/du, dh/dv)
        const float a = 0.5f * kTwoPi * f;
        return {a * std::cos(kTwoPi * f * uv.x) * std::sin(kTwoPi * f * uv.y),
                a * std::sin(kTwoPi * f * uv.x) * std::cos(kTwoPi * f * uv.y)};
    }
    // The unit tangent-space normal of the surface lifted by k·h over a unit-speed UV frame.
    glm::vec3 normal(glm::vec2 uv, float k) const {
        const glm::vec2 g = gradient(uv) * k;
        return glm::normalize(glm::vec3(-g.x, -g.y, 1.0f));
    }
};

glm::vec2 texelCentreUv(int x, int y, int w, int h) {
    return {(float(x) + 0.5f) / float(w), 1.0f - (float(y) + 0.5f) / float(h)};
}

// An encoded normal map, (n + 1) / 2, of n(uv) at texel centres.
template <class F>
Image normalMap(int size, F&& normalAt) {
    Image image(size, size, 3);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const glm::vec3 n = normalAt(texelCentreUv(x, y, size, size));
            for (int c = 0; c < 3; ++c) image.at(x, y, c) = n[c] * 0.5f + 0.5f;
        }
    return image;
}

Image heightMap(int size, const Waves& waves) {
    Image image(size, size, 1);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            image.at(x, y, 0) = waves.height(texelCentreUv(x, y, size, size));
    return image;
}

// The normal map the bump technique implies: central differences one texel apart on the height
// image (repeating), exactly what shaders/lib/maps.glsl heightGradientAt does at texel centres.
// The unit plane seen from above and a little to the side, a point light over one corner.
LoadedScene planeScene() {
    Camera c;
    c.lookAt = true, c.eye = {0.15f, -0.2f, 1.45f}, c.target = {0, 0, 0}, c.up = {0, 1, 0};
    LoadedScene s = makeScene(makeCentredPlane(8), kSize, kSize, c, {-0.6f, 0.5f, 0.8f});
    s.description.material.shininess = 32;
    s.description.material.albedo = glm::vec3(0.5f);
    s.description.material.specular = glm::vec3(0.25f);
    return s;
}

LoadedScene sphereScene() {
    Camera c;
    c.yawDegrees = 20, c.pitchDegrees = 15, c.distance = 3.2f;
    return makeScene(makeYUpUvSphere(64, 32), kSize, kSize, c, {-2.0f, 3.0f, 4.0f});
}

constexpr float kStrength = 0.05f;

TEST(RenderNormal, FlatMapEqualsPhong) {
    LoadedScene s = sphereScene();
    s.maps[int(MapSlot::kNormal)] = normalMap(64, [](glm::vec2) { return glm::vec3(0, 0, 1); });
    EXPECT_GE(shareWithin(renderWith(s, "normal-tangent-light"), renderWith(s, "phong"), 2), 0.99);
}

TEST(RenderNormal, TangentLightAgreesWithMikkTSpaceDecodeOnPlane) {
    LoadedScene s = planeScene();
    const Waves waves;
    s.maps[int(MapSlot::kNormal)] =
        normalMap(128, [&](glm::vec2 uv) { return waves.normal(uv, kStrength); });
    EXPECT_GE(shareWithin(renderWith(s, "normal-tangent-light"), renderWith(s, "normal"), 1),
              0.999);
}

TEST(RenderNormal, TangentLightAgreesWithMikkTSpaceDecodeOnSphere) {
    LoadedScene s = sphereScene();
    const Waves waves{8.0f};
    s.maps[int(MapSlot::kNormal)] =
        normalMap(256, [&](glm::vec2 uv) { return waves.normal(uv, 0.01f); });
    EXPECT_GE(shareWithin(renderWith(s, "normal-tangent-light"), renderWith(s, "normal"), 1), 0.99);
}

TEST(RenderNormal, PlaneMatchesAnalyticPerturbedNormals) {
    LoadedScene s = planeScene();
    const Waves waves;
    s.maps[int(MapSlot::kNormal)] =
        normalMap(128, [&](glm::vec2 uv) { return waves.normal(uv, kStrength); });
    const Image gpu = renderWith(s, "normal-tangent-light");
    const FrameBlock f = makeFrameBlock(initialFrameSettings(s), kSize, kSize);
    const MaterialBlock m = makeMaterialBlock(s.description.material);
    const Image cpu = rasterizeCpu(s.mesh, f, kSize, kSize, [&](const Fragment& fr) {
        // Plane frame: T = +x, B = +y, N = +z, so tangent space is world space.
        const glm::vec3 n = waves.normal(fr.uv, kStrength);
        const glm::vec3 toLight = glm::vec3(f.lightWorld) - fr.position;
        const float d = glm::length(toLight);
        const glm::vec3 v = glm::normalize(glm::vec3(f.cameraWorld) - fr.position);
        return shadeCpu(n, toLight / d, v, glm::vec3(m.albedo), 1.0f, d, f, m);
    });
    dumpForLooking(cpu, "cpu");
    EXPECT_GE(shareWithin(gpu, cpu, 2), 0.99);
}

TEST(RenderBump, AgreesWithNormalMapOfSameHeights) {
    LoadedScene s = planeScene();
    const Image heights = heightMap(128, Waves{});
    s.description.material.heightScale = kStrength;
    s.maps[int(MapSlot::kHeight)] = heights;
    // The normal map comes from the function `meso height2normal` runs (central differences,
    // repeat edges, +Y green). The plane is one mesh unit across 128 texels, so a strength of
    // kStrength mesh units per height unit is kStrength · 128 texels.
    HeightToNormalSettings settings;
    settings.heightScaleTexels = double(kStrength) * heights.width();
    const Image normals = heightToNormals(heights, settings);
    Image encoded(normals.width(), normals.height(), 3);
    for (size_t i = 0; i < normals.values().size(); ++i)
        encoded.values()[i] = normals.values()[i] * 0.5f + 0.5f;
    s.maps[int(MapSlot::kNormal)] = encoded;
    EXPECT_GE(shareWithin(renderWith(s, "bump"), renderWith(s, "normal-tangent-light"), 2), 0.99);
}

TEST(RenderBump, WithoutHeightsEqualsPhong) {
    LoadedScene s = sphereScene();
    s.maps[int(MapSlot::kHeight)] = heightMap(64, Waves{0.0f});
    EXPECT_GE(shareWithin(renderWith(s, "bump"), renderWith(s, "phong"), 1), 0.999);
}

TEST(RenderArbLegacy, MatchesNormalWithPhongLobe) {
    LoadedScene s = sphereScene();
    const Waves waves{8.0f};
    s.description.material.phongSpecular = true;
    s.maps[int(MapSlot::kNormal)] =
        normalMap(256, [&](glm::vec2 uv) { return waves.normal(uv, 0.01f); });
    EXPECT_GE(shareWithin(renderWith(s, "arb-legacy"), renderWith(s, "normal-tangent-light"), 2),
              0.99);
}

} // namespace
} // namespace meso::render
