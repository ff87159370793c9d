// The CPU reference renderer of the normal-filtering bench against analytic answers: on a flat
// normal map every filtered method is the analytic Blinn-Phong radiance of the geometric normal
// (filtering a constant changes nothing), the truth is that radiance averaged over the pixel,
// and the supersampled truth converges as its samples grow.
#include <meso_support/filter/reference_renderer.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace meso::reference {
namespace {

DecodedNormals flatNormals(int size) {
    DecodedNormals n;
    n.width = n.height = size;
    n.normals.assign(size_t(size) * size_t(size), glm::vec3(0, 0, 1));
    return n;
}

// Blinn-Phong written out: diffuse l.z + specular (e + 2) / 2π (n.h)^e l.z / 4, n = (0, 0, 1).
double analyticRadiance(const Material& m, const Hit& hit, const dvec3& light) {
    const dvec3 l(glm::dot(light, hit.tangent), glm::dot(light, hit.bitangent),
                  glm::dot(light, hit.normal));
    const dvec3 v(glm::dot(hit.view, hit.tangent), glm::dot(hit.view, hit.bitangent),
                  glm::dot(hit.view, hit.normal));
    const dvec3 h = glm::normalize(l + v);
    const double ndf =
        (m.exponent + 2) / (2 * std::numbers::pi) * std::pow(std::max(h.z, 0.0), m.exponent);
    return m.diffuse * std::max(l.z, 0.0) + m.specular * ndf * std::max(l.z, 0.0) / 4;
}

TEST(ReferenceRenderer, FlatMapGivesTheAnalyticBlinnPhongValueForEveryFilter) {
    const Scene scene = planeScene(48, 32);
    const Chains chains = buildChains(flatNormals(64));
    const Material m;
    const std::vector<Footprint> fp = footprints(scene, 64, 64);
    int checked = 0;
    for (Method method : {Method::kNaive, Method::kToksvig, Method::kVmf1}) {
        const Image image = renderFiltered(method, scene, chains, m, fp);
        for (int y = 0; y < scene.height; ++y)
            for (int x = 0; x < scene.width; ++x) {
                const Hit hit = scene.cast(x + 0.5, y + 0.5);
                if (!hit.ok) continue;
                const double expected = analyticRadiance(m, hit, scene.light);
                ASSERT_NEAR(image.at(x, y, 0), expected, 1e-4 + 5e-3 * expected)
                    << methodName(method) << " at " << x << ", " << y;
                ++checked;
            }
    }
    EXPECT_GT(checked, 1000);
}

TEST(ReferenceRenderer, FlatMapTruthIsTheRadianceAveragedOverThePixel) {
    const Scene scene = sphereScene(40);
    const Chains chains = buildChains(flatNormals(32));
    const Material m;
    const std::vector<Footprint> fp = footprints(scene, 32, 32);
    const Image truth = renderTruth(scene, chains, m, fp, {8, 8});
    // Away from the rim and the highlight the radiance is smooth: the pixel mean is close to
    // the pixel-centre value.
    int checked = 0;
    for (int y = 0; y < scene.height; ++y)
        for (int x = 0; x < scene.width; ++x) {
            const Footprint& f = fp[size_t(y) * size_t(scene.width) + size_t(x)];
            const Hit hit = scene.cast(x + 0.5, y + 0.5);
            if (!f.interior || hit.normal.z < 0.3) continue;
            const double centre = analyticRadiance(m, hit, scene.light);
            if (centre > 0.2) continue; // the highlight's peak varies within a pixel
            EXPECT_NEAR(truth.at(x, y, 0), centre, 0.01 + 0.05 * centre) << x << ", " << y;
            ++checked;
        }
    EXPECT_GT(checked, 300);
}

TEST(ReferenceRenderer, SupersampledTruthConverges) {
    const Scene scene = planeScene(64, 40);
    const Chains chains = buildChains(bumpNormals(128, 128, 4, 12, 7));
    const Material m;
    const std::vector<Footprint> fp = footprints(scene, 128, 128);
    const Image reference = renderTruth(scene, chains, m, fp, {32, 32});
    auto errorAt = [&](int n) {
        size_t count = 0;
        return rmse(renderTruth(scene, chains, m, fp, {n, n}), reference, fp, 0, 1e9, scene, count);
    };
    const double e2 = errorAt(2), e4 = errorAt(4), e8 = errorAt(8);
    EXPECT_GT(e2, e4);
    EXPECT_GT(e4, e8);
    EXPECT_LT(e8, 0.5 * e2);
}

} // namespace
} // namespace meso::reference
