// Displacement techniques rendered on EGL (llvmpipe in CI), judged against real geometry:
// hit points on a step height field against the ground-truth mesh, self-shadowing of a known
// region, LOD fade continuity during a dolly, and tessellation without cracks across UV seams.
#include <meso/displace/ground_truth_mesh.h>
#include <meso_support/displace/test_height_maps.h>
#include <meso/render/offscreen.h>
#include <meso/render/scene_renderer.h>
#include <meso/render/technique_registry.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace meso {
namespace {

using render::LoadedScene;

const glm::vec3 kBackground{7.0f, 7.0f, 7.0f}; // outside every hit value and colour

LoadedScene planeScene(const Image& height, int cells, glm::vec3 eye, int size) {
    LoadedScene scene;
    scene.mesh = makeBaseMesh(planeSurface(1.0f), cells);
    scene.radius = 0.75f;
    scene.maps[int(render::MapSlot::kHeight)] = height;
    render::SceneDescription& d = scene.description;
    d.width = d.height = size;
    d.camera.lookAt = true;
    d.camera.eye = eye;
    d.camera.target = glm::vec3(0.0f);
    d.camera.up = glm::vec3(0, 1, 0);
    d.background = kBackground;
    d.light.placed = true;
    d.light.positionWorld = glm::vec3(2.0f, 0.0f, 1.2f);
    d.material.heightScale = 0.1f;
    d.material.ambient = 0.05f;
    d.material.specular = glm::vec3(0.0f);
    return scene;
}

// Renders `technique` with the given parameters; fails the test on any error.
Image renderWith(const LoadedScene& scene, const std::string& technique,
                 const std::map<std::string, float>& parameters) {
    auto created = render::createTechnique(technique);
    EXPECT_TRUE(created.ok());
    if (!created.ok()) return {};
    auto values = render::techniqueValues((*created)->info(), parameters);
    EXPECT_TRUE(values.ok()) << values.error().message();
    if (!values.ok()) return {};
    auto result = render::renderOffscreen(scene, **created, *values);
    EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message());
    if (!result.ok()) return {};
    return result->image;
}

bool haveGl() {
    auto context = render::headlessContext(render::GlProfile::kCore45);
    return context.ok();
}

// Mean distance in texels between two hit images (texel / size in RG), over pixels where both
// see the surface and the ground truth's hit is inside [margin, 1 - margin]² of the tile (the
// per-pixel methods wrap past the plane's edge, the real geometry ends there).
double meanTexelError(const Image& method, const Image& truth, int mapWidth, int mapHeight,
                      float margin) {
    double sum = 0;
    int count = 0;
    for (int y = 0; y < truth.height(); ++y) {
        for (int x = 0; x < truth.width(); ++x) {
            const float* t = truth.pixel(x, y);
            const float* m = method.pixel(x, y);
            if (t[0] > 2 || m[0] > 2) continue;
            if (t[0] < margin || t[0] > 1 - margin || t[1] < margin || t[1] > 1 - margin) continue;
            double dx = (m[0] - t[0]) * mapWidth, dy = (m[1] - t[1]) * mapHeight;
            sum += std::sqrt(dx * dx + dy * dy);
            ++count;
        }
    }
    EXPECT_GT(count, truth.width() * truth.height() / 8);
    return count ? sum / count : 1e9;
}

class DisplacementRender : public ::testing::Test {
protected:
    void SetUp() override {
        if (!haveGl()) GTEST_SKIP() << "no OpenGL 4.5 context";
    }
};

// The step map varies along x only, so its bilinear surface is the piecewise-linear ramp the
// ground-truth mesh (two vertices per texel, base vertices on texel corners) reproduces exactly.
struct StepHits {
    Image height = makeTestHeightMap(TestHeightMap::kStep, 64);
    LoadedScene scene = planeScene(height, 16, glm::vec3(0.55f, -0.45f, 0.9f), 128);
    Image truth = renderWith(scene, "ground-truth", {{"output", 1}});
};

StepHits& stepHits() {
    static StepHits hits;
    return hits;
}

double stepError(const std::string& technique, std::map<std::string, float> parameters) {
    parameters["output"] = 1;
    StepHits& s = stepHits();
    return meanTexelError(renderWith(s.scene, technique, parameters), s.truth, 64, 64, 0.12f);
}

TEST_F(DisplacementRender, MaxMipHitsWithinHalfATexel) { EXPECT_LT(stepError("maxmip", {}), 0.5); }

// Bumps vary along both texel axes (the step only along x): catches a swapped corner or row.
TEST_F(DisplacementRender, MaxMipMatchesReliefOnBumps) {
    Image height = makeTestHeightMap(TestHeightMap::kSmoothBumps, 64);
    LoadedScene scene = planeScene(height, 16, glm::vec3(0.55f, -0.45f, 0.9f), 128);
    Image relief =
        renderWith(scene, "relief", {{"output", 1}, {"min-steps", 256}, {"max-steps", 256}});
    Image maxmip = renderWith(scene, "maxmip", {{"output", 1}});
    EXPECT_LT(meanTexelError(maxmip, relief, 64, 64, 0.12f), 0.1);
}

// A non-power-of-two step, 45 × 27 texels (plateau for 20 ≤ x < 37): the max mipmap's edge
// nodes cover fewer cells and its texture is padded to 64 × 32; the hits must still match the
// real geometry's to well under half a texel, as on the power-of-two map.
TEST_F(DisplacementRender, MaxMipHitsWithinHalfATexelOnANonPowerOfTwoMap) {
    Image height(45, 27, 1);
    for (int y = 0; y < 27; ++y)
        for (int x = 20; x < 37; ++x) height.at(x, y, 0) = 1.0f;
    LoadedScene scene = planeScene(height, 16, glm::vec3(0.55f, -0.45f, 0.9f), 128);
    Image truth = renderWith(scene, "ground-truth", {{"output", 1}});
    Image maxmip = renderWith(scene, "maxmip", {{"output", 1}});
    const double maxmipError = meanTexelError(maxmip, truth, 45, 27, 0.12f);
    EXPECT_LT(maxmipError, 0.5);
    // Parallax's one fetch misses the walls: the measure tells a wrong hit from a right one.
    Image parallax = renderWith(scene, "parallax", {{"output", 1}});
    EXPECT_GT(meanTexelError(parallax, truth, 45, 27, 0.12f), 4.0 * maxmipError);
}

TEST_F(DisplacementRender, ReliefHitsWithinHalfATexel) {
    EXPECT_LT(stepError("relief", {{"min-steps", 16}, {"max-steps", 64}}), 0.5);
}

TEST_F(DisplacementRender, PomHitsWithinHalfATexel) {
    EXPECT_LT(stepError("pom", {{"min-steps", 16}, {"max-steps", 64}}), 0.5);
}

TEST_F(DisplacementRender, SteepHitsWithinOneLayer) {
    // One layer at this view: ~7 texels of sideways travel over the depth / 16 layers.
    EXPECT_LT(stepError("steep", {{"min-steps", 16}, {"max-steps", 64}}), 7.0 / 16.0 + 0.1);
}

TEST_F(DisplacementRender, SteepErrorFallsWithSteps) {
    double coarse = stepError("steep", {{"min-steps", 4}, {"max-steps", 4}});
    double fine = stepError("steep", {{"min-steps", 32}, {"max-steps", 32}});
    EXPECT_LT(fine, 0.5 * coarse);
}

TEST_F(DisplacementRender, ParallaxIsFarWorseThanMaxMip) {
    // One fetch cannot find the wall: its error is several times the exact march's.
    EXPECT_GT(stepError("parallax", {}), 4.0 * stepError("maxmip", {}));
}

// Self-shadowing: the light (2, 0, 1.2) is up at about 31° towards +x, so the plateau (u from
// 0.5) throws a shadow 0.1 / tan 31° ≈ 0.17 mesh units (11 texels) long on the floor before it.
float meanBrightness(const Image& image, const LoadedScene& scene, float u0, float u1) {
    render::FrameSettings settings = render::initialFrameSettings(scene);
    render::FrameBlock frame = render::makeFrameBlock(settings, image.width(), image.height());
    double sum = 0;
    int count = 0;
    for (float u = u0; u <= u1; u += 0.01f) {
        for (float v = 0.3f; v <= 0.7f; v += 0.01f) {
            glm::vec4 clip = frame.projection * frame.view * glm::vec4(u - 0.5f, v - 0.5f, 0, 1);
            int px = int((clip.x / clip.w * 0.5f + 0.5f) * float(image.width()));
            int py = int((0.5f - clip.y / clip.w * 0.5f) * float(image.height()));
            sum += image.at(px, py, 0);
            ++count;
        }
    }
    return float(sum / count);
}

TEST_F(DisplacementRender, FloorBeforeTheWallIsInShadow) {
    Image height = makeTestHeightMap(TestHeightMap::kStep, 64);
    LoadedScene scene = planeScene(height, 8, glm::vec3(0.0f, 0.0f, 2.0f), 128);
    Image shadowed = renderWith(scene, "relief", {{"shadows", 1}, {"shadow-steps", 64}});
    float inShadow = meanBrightness(shadowed, scene, 0.38f, 0.46f);
    float lit = meanBrightness(shadowed, scene, 0.10f, 0.25f);
    EXPECT_LT(inShadow, 0.4f * lit);
}

TEST_F(DisplacementRender, WithoutShadowsTheSameFloorIsLit) {
    Image height = makeTestHeightMap(TestHeightMap::kStep, 64);
    LoadedScene scene = planeScene(height, 8, glm::vec3(0.0f, 0.0f, 2.0f), 128);
    Image plain = renderWith(scene, "relief", {{"shadows", 0}});
    EXPECT_GT(meanBrightness(plain, scene, 0.38f, 0.46f),
              0.85f * meanBrightness(plain, scene, 0.10f, 0.25f));
}

// LOD: the fade factor depends only on the eye distance, so dollying the eye by Δ changes it
// exactly as sliding the fade window [lod-start, lod-end] by -Δ does. The test slides the window
// with the camera held still, which isolates the LOD's frame-to-frame change from the motion
// itself: with a smoothstep over a width W, no frame may change by more than
// 1.5 Δ / W (the smoothstep's steepest slope) times the full-to-bump difference A, times 2 for
// the image's nonlinearity in the height scale (a half-scale image is not the average of the
// two ends). A hard switch changes a whole band of pixels at once and breaks the bound.
struct LodSweep {
    double maxDifference = 0; // mean |frame - previous frame| over pixels, largest over frames
    double fullToBump = 0;    // A: mean |full displacement - bump mapping|
};

double meanAbsDifference(const Image& a, const Image& b) {
    double sum = 0;
    for (size_t i = 0; i < a.values().size(); ++i) sum += std::abs(a.values()[i] - b.values()[i]);
    return sum / double(a.values().size());
}

LodSweep sweepLod(float width, float step) {
    Image height = makeTestHeightMap(TestHeightMap::kBricks, 64);
    const bool sanitized = std::getenv("MESO_SANITIZED") != nullptr;
    LoadedScene scene = planeScene(height, 4, glm::vec3(0.0f, 0.0f, 1.5f), sanitized ? 48 : 64);
    scene.description.background = glm::vec3(0.0f);
    LodSweep sweep;
    Image full = renderWith(scene, "pom", {});
    Image bump = renderWith(scene, "pom", {{"lod-start", 1e-4f}, {"lod-end", 2e-4f}});
    sweep.fullToBump = meanAbsDifference(full, bump);
    Image previous;
    // The window's start slides from 1.7 (all fragments, 1.5 to 1.6 away, fully displaced)
    // down until its end passes 1.5 (all bump mapped).
    for (float start = 1.7f; start + width > 1.45f - step; start -= step) {
        Image image = renderWith(scene, "pom", {{"lod-start", start}, {"lod-end", start + width}});
        if (!previous.empty())
            sweep.maxDifference = std::max(sweep.maxDifference, meanAbsDifference(image, previous));
        previous = std::move(image);
    }
    return sweep;
}

TEST_F(DisplacementRender, LodFadeChangesEachFrameWithinTheBound) {
    const float width = 0.6f, step = 0.05f;
    LodSweep sweep = sweepLod(width, step);
    EXPECT_GT(sweep.fullToBump, 0.005); // the fade has something to fade
    EXPECT_LE(sweep.maxDifference, 2.0 * 1.5 * step / width * sweep.fullToBump);
}

TEST_F(DisplacementRender, HardLodSwitchBreaksTheBound) {
    // The same measure catches a threshold without a fade (so the bound above means something).
    const float width = 1e-4f, step = 0.05f;
    LodSweep sweep = sweepLod(width, step);
    EXPECT_GT(sweep.maxDifference, 1.5 * 2.0 * 1.5 * step / 0.6 * sweep.fullToBump)
        << sweep.maxDifference << " " << sweep.fullToBump;
}

// Tessellation cracks: a plane split along x = 0 into two halves with their own vertices, the
// right half's uvs shifted by +1 (a UV seam over a periodic map), on a background no surface
// colour can have. Every pixel well inside the flat plane's footprint must be covered.
Mesh seamPlane() {
    Mesh mesh = makeBaseMesh(planeSurface(1.0f), 8);
    Mesh split;
    split.uvSets.resize(1);
    for (int half = 0; half < 2; ++half) {
        uint32_t base = uint32_t(split.positions.size());
        for (size_t v = 0; v < mesh.vertexCount(); ++v) {
            split.positions.push_back(mesh.positions[v]);
            split.normals.push_back(mesh.normals[v]);
            split.tangents.push_back(mesh.tangents[v]);
            split.uvSets[0].push_back(mesh.uvSets[0][v] + glm::vec2(float(half), 0.0f));
        }
        for (size_t t = 0; t < mesh.triangleCount(); ++t) {
            glm::vec3 centre = (mesh.cornerPosition(3 * t) + mesh.cornerPosition(3 * t + 1) +
                                mesh.cornerPosition(3 * t + 2)) /
                               3.0f;
            if ((centre.x > 0) != (half == 1)) continue;
            for (int c = 0; c < 3; ++c) split.indices.push_back(base + mesh.indices[3 * t + c]);
        }
    }
    return split;
}

TEST_F(DisplacementRender, TessellationHasNoCracksAcrossSeams) {
    Image height = makeTestHeightMap(TestHeightMap::kBricks, 64);
    LoadedScene scene = planeScene(height, 8, glm::vec3(0.4f, -0.7f, 0.8f), 128);
    scene.mesh = seamPlane();
    scene.description.background = glm::vec3(1.0f, 0.0f, 1.0f);
    scene.description.material.heightScale = 0.05f;
    Image flat = renderWith(scene, "phong", {});
    Image tessellated =
        renderWith(scene, "tessellation", {{"pixels-per-edge", 3}, {"base-height", 0}});
    ASSERT_FALSE(flat.empty());
    auto isBackground = [](const Image& image, int x, int y) {
        const float* p = image.pixel(x, y);
        return p[0] > 0.99f && p[1] < 0.01f && p[2] > 0.99f;
    };
    int inside = 0, holes = 0;
    const int erode = 4; // the displaced border may move this far from the flat one
    for (int y = erode; y < flat.height() - erode; ++y) {
        for (int x = erode; x < flat.width() - erode; ++x) {
            bool interior = true;
            for (int dy = -erode; dy <= erode && interior; ++dy)
                for (int dx = -erode; dx <= erode && interior; ++dx)
                    interior = !isBackground(flat, x + dx, y + dy);
            if (!interior) continue;
            ++inside;
            holes += isBackground(tessellated, x, y);
        }
    }
    EXPECT_GT(inside, 2000);
    EXPECT_EQ(holes, 0);
}

} // namespace
} // namespace meso
