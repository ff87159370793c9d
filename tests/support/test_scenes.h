// Test helpers for the renderer's tests (header-only, included by *_test.cpp only; the meshes
// are mesh/procedural.h's makeCentredPlane and makeYUpUvSphere): a CPU rasterizer that interpolates
// attributes the way OpenGL does (perspective-correct, pixel centres), and image comparison in
// 8-bit sRGB.
#pragma once

#include <meso/core/image.h>
#include <meso/io/image/image_io.h>
#include <meso/mesh/mesh.h>
#include <meso_support/mesh/procedural.h>
#include <meso/render/bindings.h>
#include <meso/render/scene.h>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <numbers>

namespace meso::render::test {

inline bool sanitized() { return std::getenv("MESO_SANITIZED") != nullptr; }

// With MESO_TEST_DUMP=<folder>, writes `image` (linear colour, stored as sRGB) to
// <folder>/<suite>.<test>.<name>.png so that a rendering test's pictures can be looked at.
inline void dumpForLooking(const Image& image, const std::string& name) {
    const char* folder = std::getenv("MESO_TEST_DUMP");
    if (!folder) return;
    const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
    ImageWriteOptions o;
    o.space = ColorSpace::kSrgb;
    const std::string path = std::string(folder) + "/" + info->test_suite_name() + "." +
                             info->name() + "." + name + ".png";
    EXPECT_TRUE(writeImage(path, image, o).ok());
}

// A scene around `mesh` at width × height with the given camera and light; no maps.
inline LoadedScene makeScene(Mesh mesh, int width, int height, const Camera& camera,
                             const glm::vec3& light) {
    LoadedScene s;
    s.mesh = std::move(mesh);
    s.description.width = width;
    s.description.height = height;
    s.description.camera = camera;
    s.description.light.placed = true;
    s.description.light.positionWorld = light;
    float radius = 0;
    for (const glm::vec3& p : s.mesh.positions)
        radius = std::max(radius, glm::length(p - camera.target));
    s.radius = radius;
    return s;
}

// What the rasterizer hands the shading callback at one pixel centre: object-space attributes
// interpolated perspective-correctly, as the GPU's varyings are (unnormalized).
struct Fragment {
    glm::vec3 position, normal;
    glm::vec2 uv;
    glm::vec4 tangent;
};

// Rasterizes `mesh` with `frame`'s matrices into an image of width × height (row 0 at the
// top), calling shade(fragment) for the nearest triangle covering each pixel centre; uncovered
// pixels are `background`. Top-left fill rules are not modelled: edge pixels may differ from the
// GPU's, which is why comparisons allow a small share of outliers.
inline Image rasterizeCpu(const Mesh& mesh, const FrameBlock& frame, int width, int height,
                          const std::function<glm::vec3(const Fragment&)>& shade,
                          const glm::vec3& background = glm::vec3(0)) {
    Image image(width, height, 3);
    std::vector<float> depth(size_t(width) * size_t(height), std::numeric_limits<float>::max());
    std::vector<Fragment> frags(depth.size());
    std::vector<char> covered(depth.size(), 0);
    const glm::mat4 mvp = frame.projection * frame.modelView;
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        glm::vec4 clip[3];
        glm::vec2 screen[3];
        float z[3];
        uint32_t v[3];
        bool behind = false;
        for (int k = 0; k < 3; ++k) {
            v[k] = mesh.indices[3 * t + size_t(k)];
            clip[k] = mvp * glm::vec4(mesh.positions[v[k]], 1.0f);
            if (clip[k].w <= 0) behind = true;
            const glm::vec3 ndc = glm::vec3(clip[k]) / clip[k].w;
            screen[k] = {(ndc.x + 1) * 0.5f * float(width), (ndc.y + 1) * 0.5f * float(height)};
            z[k] = ndc.z;
        }
        if (behind) continue;
        const float area = (screen[1].x - screen[0].x) * (screen[2].y - screen[0].y) -
                           (screen[2].x - screen[0].x) * (screen[1].y - screen[0].y);
        if (std::abs(area) < 1e-12f) continue;
        const int x0 =
            std::max(0, int(std::floor(std::min({screen[0].x, screen[1].x, screen[2].x}))));
        const int x1 =
            std::min(width - 1, int(std::ceil(std::max({screen[0].x, screen[1].x, screen[2].x}))));
        const int y0 =
            std::max(0, int(std::floor(std::min({screen[0].y, screen[1].y, screen[2].y}))));
        const int y1 =
            std::min(height - 1, int(std::ceil(std::max({screen[0].y, screen[1].y, screen[2].y}))));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
                float b[3];
                for (int k = 0; k < 3; ++k) {
                    const glm::vec2 a = screen[(k + 1) % 3], c = screen[(k + 2) % 3];
                    b[k] = ((c.x - a.x) * (p.y - a.y) - (p.x - a.x) * (c.y - a.y)) / area;
                }
                if (b[0] < 0 || b[1] < 0 || b[2] < 0) continue;
                const float zs = b[0] * z[0] + b[1] * z[1] + b[2] * z[2];
                const size_t i = size_t(height - 1 - y) * size_t(width) + size_t(x);
                if (zs >= depth[i]) continue;
                depth[i] = zs;
                // Perspective-correct weights: b_k / w_k, normalized.
                float w[3], sum = 0;
                for (int k = 0; k < 3; ++k) sum += (w[k] = b[k] / clip[k].w);
                Fragment f{};
                for (int k = 0; k < 3; ++k) {
                    const float wk = w[k] / sum;
                    f.position += wk * mesh.positions[v[k]];
                    if (mesh.hasNormals()) f.normal += wk * mesh.normals[v[k]];
                    if (mesh.hasUvs()) f.uv += wk * mesh.uvSets[0][v[k]];
                    if (mesh.hasTangents()) f.tangent += wk * mesh.tangents[v[k]];
                }
                frags[i] = f;
                covered[i] = 1;
            }
    }
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const size_t i = size_t(y) * size_t(width) + size_t(x);
            const glm::vec3 c = covered[i] ? shade(frags[i]) : background;
            float* px = image.pixel(x, y);
            px[0] = c.x, px[1] = c.y, px[2] = c.z;
        }
    return image;
}

// Per-pixel largest channel difference of two linear images after 8-bit sRGB encoding, in
// codes (0..255).
inline std::vector<int> srgbCodeDifferences(const Image& a, const Image& b) {
    std::vector<int> out(a.pixelCount());
    for (size_t i = 0; i < a.pixelCount(); ++i) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            const int ca = quantizeUnorm8(linearToSrgb(a.data()[i * 3 + size_t(c)]));
            const int cb = quantizeUnorm8(linearToSrgb(b.data()[i * 3 + size_t(c)]));
            worst = std::max(worst, std::abs(ca - cb));
        }
        out[i] = worst;
    }
    return out;
}

// Share of pixels whose sRGB codes differ by at most `codes` in every channel.
inline double shareWithin(const Image& a, const Image& b, int codes) {
    const std::vector<int> d = srgbCodeDifferences(a, b);
    return double(std::count_if(d.begin(), d.end(), [codes](int x) { return x <= codes; })) /
           double(d.size());
}

// The sRGB code of channel c at pixel (x, y).
inline int srgbCode(const Image& image, int x, int y, int c) {
    return quantizeUnorm8(linearToSrgb(image.at(x, y, c)));
}

} // namespace meso::render::test
