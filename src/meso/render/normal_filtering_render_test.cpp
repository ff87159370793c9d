// The normal-filtering techniques on the headless context: on a flat map they must equal plain
// normal mapping (an unfiltered texel gives the material's own lobe), and on a V-groove map seen
// from far (about 64 texels per pixel) they must come much closer to the supersampled truth than
// conventional mip-mapping, which flattens the groove into a mirror.
#include <meso/io/image/image_io.h>
#include <meso/render/offscreen.h>
#include <meso/render/technique_registry.h>
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace meso::render {
namespace {

using namespace meso::render::test;

constexpr int kSize = 160;

Image renderWith(const LoadedScene& scene, const std::string& technique) {
    Result<std::unique_ptr<Technique>> t = createTechnique(technique);
    EXPECT_TRUE(t.ok());
    if (!t.ok()) return Image(kSize, kSize, 3);
    Result<TechniqueBlock> values = techniqueValues((*t)->info(), {});
    EXPECT_TRUE(values.ok());
    Result<OffscreenResult> r = renderOffscreen(scene, **t, *values);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
    if (!r.ok()) return Image(kSize, kSize, 3);
    dumpForLooking(r->image, technique);
    return r->image;
}

// Root mean square difference of linear green.
double rmse(const Image& a, const Image& b) {
    double sum = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const double d = double(a.at(x, y, 1)) - b.at(x, y, 1);
            sum += d * d;
        }
    return std::sqrt(sum / double(a.pixelCount()));
}

// A size × size normal map: flat, or V-grooves: runs of four columns alternately tilted ±angle
// about y (runs, so that the truth's bilinear samples mostly see pure facets).
Image grooveMap(int size, float angle) {
    Image map(size, size, 3);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float sx = ((x / 4) % 2 ? -1.0f : 1.0f) * std::sin(angle);
            map.at(x, y, 0) = 0.5f + 0.5f * sx;
            map.at(x, y, 1) = 0.5f;
            map.at(x, y, 2) = 0.5f + 0.5f * std::cos(angle);
        }
    return map;
}

// A unit plane seen from straight above (about 64 pixels across), light at the eye, so the
// flat surface's mirror highlight covers it.
LoadedScene grooveScene(float angle, int mapSize) {
    Camera c;
    c.lookAt = true, c.eye = {0, 0, 3}, c.target = {0, 0, 0}, c.up = {0, 1, 0};
    LoadedScene s = makeScene(makeCentredPlane(4, 1.0f), kSize, kSize, c, {0.2f, 0.1f, 3.0f});
    s.description.material.shininess = 64;
    s.description.material.albedo = glm::vec3(0.1f); // keep the highlight below saturation
    s.description.material.specular = glm::vec3(0.6f);
    s.maps[int(MapSlot::kNormal)] = grooveMap(mapSize, angle);
    return s;
}

TEST(RenderNormalFiltering, FlatMapGivesPlainNormalMapping) {
    const LoadedScene s = grooveScene(0.0f, 256);
    const Image reference = renderWith(s, "normal-tangent-light");
    for (const char* technique : {"toksvig", "lean", "vmf", "supersampled"})
        EXPECT_GE(shareWithin(renderWith(s, technique), reference, 2), 0.99) << technique;
    // texture-space resamples its lit atlas bilinearly: about 1% of the pixels (the plane's
    // border ring) differ by more than 2 codes.
    EXPECT_GE(shareWithin(renderWith(s, "texture-space"), reference, 2), 0.98);
}

TEST(RenderNormalFiltering, FilteredLobesFollowTheSupersampledGroove) {
    // 512 texels over about 64 pixels: 8 per pixel, where naive mip-mapping visibly fails.
    const LoadedScene s = grooveScene(0.3f, 512);
    const Image truth = renderWith(s, "supersampled");
    const double mip = rmse(renderWith(s, "normal-tangent-light"), truth);
    EXPECT_GT(mip, 0.1); // the mirror highlight the groove does not have
    // Toksvig and LEAN widen the flat normal's lobe into one wide lobe; the groove's truth is
    // two facet lobes, which only the vMF mixture can hold.
    for (const char* technique : {"toksvig", "lean"})
        EXPECT_LT(rmse(renderWith(s, technique), truth), mip / 2) << technique;
    EXPECT_LT(rmse(renderWith(s, "vmf"), truth), mip / 4);
    // Lighting every texel first, filtering after: as close as the mixture.
    EXPECT_LT(rmse(renderWith(s, "texture-space"), truth), mip / 4);
}

TEST(RenderNormalFiltering, BoxIsConventionalMipMappingThroughTheFootprintSampler) {
    // The bench's baseline: on the groove from far it loses the groove like `normal` does.
    const LoadedScene s = grooveScene(0.3f, 512);
    const Image truth = renderWith(s, "supersampled");
    const double normal = rmse(renderWith(s, "normal-tangent-light"), truth);
    EXPECT_NEAR(rmse(renderWith(s, "box"), truth), normal, 0.15 * normal);
}

TEST(RenderNormalFiltering, DebugFootprintReportsTheTexelsPerPixel) {
    // Seen from straight above at distance 3 with a 40° field of view, a pixel spans
    // 2 · 3 · tan 20° / kSize mesh units, and the unit plane holds the map's 512 texels per unit.
    const LoadedScene s = grooveScene(0.0f, 512);
    const Image footprint = renderWith(s, "debug-footprint");
    const double across = 512.0 * 2.0 * 3.0 * std::tan(20.0 * std::numbers::pi / 180.0) / kSize;
    const int c = kSize / 2;
    EXPECT_NEAR(footprint.at(c, c, 0), across * across, 0.02 * across * across);
    EXPECT_EQ(footprint.at(c, c, 1), 1.0f);                      // isotropic: one probe
    EXPECT_NEAR(footprint.at(c, c, 2), std::log2(across), 0.02); // OpenGL's level of detail
    EXPECT_EQ(footprint.at(2, 2, 0), 0.0f);                      // off the plane
}

} // namespace
} // namespace meso::render
