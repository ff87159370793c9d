#include <meso_support/displace/inverse_displacement_eval.h>

#include <meso/core/check.h>
#include <meso/core/parallel.h>
#include <meso/displace/height_march.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

namespace meso {
namespace {

constexpr float kDegrees = std::numbers::pi_v<float> / 180.0f;

struct Camera {
    glm::vec3 eye, forward, right, up;
    float tanHalfFov;
};

Camera makeCamera(const PlaneView& view, const PlaneScene& scene) {
    float polar = view.polarDegrees * kDegrees, azimuth = 30.0f * kDegrees;
    Camera c;
    c.eye =
        view.distanceMeshUnits * glm::vec3(std::sin(polar) * std::cos(azimuth),
                                           std::sin(polar) * std::sin(azimuth), std::cos(polar));
    c.forward = glm::normalize(-c.eye);
    glm::vec3 worldUp = std::abs(c.forward.z) > 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
    c.right = glm::normalize(glm::cross(c.forward, worldUp));
    c.up = glm::cross(c.right, c.forward);
    c.tanHalfFov = std::tan(0.5f * scene.fovDegrees * kDegrees);
    return c;
}

// The CPU twin of shading.glsl.
glm::vec3 shade(const HeightField& field, glm::vec2 texel, float depthTexels,
                glm::vec3 towardLight) {
    float hl = field.sample(texel - glm::vec2(1, 0)), hr = field.sample(texel + glm::vec2(1, 0));
    float hu = field.sample(texel - glm::vec2(0, 1)), hd = field.sample(texel + glm::vec2(0, 1));
    float dhdx = 0.5f * (hr - hl) * depthTexels, dhdy = 0.5f * (hd - hu) * depthTexels;
    glm::vec3 n = glm::normalize(glm::vec3(-dhdx, dhdy, 1.0f));
    int cx = int(std::floor(texel.x / 8.0f)), cy = int(std::floor(texel.y / 8.0f));
    glm::vec3 albedo =
        ((cx + cy) & 1) == 0 ? glm::vec3(0.85f, 0.8f, 0.7f) : glm::vec3(0.35f, 0.4f, 0.5f);
    float diffuse = std::max(glm::dot(n, glm::normalize(towardLight)), 0.0f);
    return albedo * (0.15f + 0.85f * diffuse);
}

LayerHit runMethod(const HeightField& field, const MaxMipmap& mips, const MarchMethod& method,
                   const LayerRay& ray) {
    int maxSteps = method.maxSteps, minSteps = std::max(1, method.maxSteps / 4);
    int steps = adaptiveStepCount(ray.cosTheta, minSteps, maxSteps);
    switch (method.technique) {
    case DisplaceTechnique::kParallax: return marchParallax(field, ray);
    case DisplaceTechnique::kSteep: return marchSteep(field, ray, steps);
    case DisplaceTechnique::kPom: return marchPom(field, ray, steps);
    case DisplaceTechnique::kRelief: return marchRelief(field, ray, steps, method.binarySteps);
    case DisplaceTechnique::kMaxMip: return marchMaxMip(field, mips, ray);
    default: MESO_CHECK(false, "only per-pixel techniques are evaluated on the CPU");
    }
    return {};
}

struct PartialSums {
    double texelError = 0, depthError = 0, colourSquared = 0, fetches = 0, fetchesExact = 0;
    int pixels = 0;
};

} // namespace

MethodMetrics evaluateOnPlane(const HeightField& field, const MaxMipmap& mips,
                              const MarchMethod& method, const PlaneView& view,
                              const PlaneScene& scene) {
    const Camera camera = makeCamera(view, scene);
    const int size = scene.imageSize;
    const float texelsPerMeshUnit = float(field.width()) / scene.planeSizeMeshUnits;
    const float depthTexels = scene.heightScaleMeshUnits * texelsPerMeshUnit;
    MethodMetrics metrics;
    metrics.colour = Image(size, size, 3);
    metrics.reference = Image(size, size, 3);

    // The reference first, so its cost does not land in the method's time.
    std::vector<LayerRay> rays(size_t(size) * size_t(size));
    std::vector<LayerHit> exact(rays.size());
    std::vector<char> seen(rays.size(), 0);
    parallelFor(size_t(size), 4, [&](size_t begin, size_t end) {
        for (int y = int(begin); y < int(end); ++y) {
            for (int x = 0; x < size; ++x) {
                float sx = (2.0f * (float(x) + 0.5f) / float(size) - 1.0f) * camera.tanHalfFov;
                float sy = (1.0f - 2.0f * (float(y) + 0.5f) / float(size)) * camera.tanHalfFov;
                glm::vec3 dir = glm::normalize(camera.forward + sx * camera.right + sy * camera.up);
                size_t index = size_t(y) * size_t(size) + size_t(x);
                if (dir.z > -1e-3f) continue;
                glm::vec3 hitPlane = camera.eye + dir * (-camera.eye.z / dir.z);
                // Pixels looking past three tiles away are left out (the horizon region).
                if (std::max(std::abs(hitPlane.x), std::abs(hitPlane.y)) >
                    1.5f * scene.planeSizeMeshUnits)
                    continue;
                glm::vec2 uv = glm::vec2(hitPlane) / scene.planeSizeMeshUnits + 0.5f;
                glm::vec2 texel(uv.x * float(field.width()), (1.0f - uv.y) * float(field.height()));
                rays[index] = layerRayFromTangent(texel, -dir, depthTexels);
                exact[index] = traceExact(field, rays[index]);
                seen[index] = 1;
                glm::vec3 c = shade(field, exact[index].texel, depthTexels, scene.towardLight);
                for (int k = 0; k < 3; ++k) metrics.reference.at(x, y, k) = c[k];
            }
        }
    });

    std::vector<LayerHit> hits(rays.size());
    auto start = std::chrono::steady_clock::now();
    parallelFor(size_t(size), 4, [&](size_t begin, size_t end) {
        for (size_t index = begin * size_t(size); index < end * size_t(size); ++index)
            if (seen[index]) hits[index] = runMethod(field, mips, method, rays[index]);
    });
    metrics.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

    const size_t grain = 8;
    std::vector<PartialSums> partial(chunkCount(size_t(size), grain));
    parallelFor(size_t(size), grain, [&](size_t begin, size_t end) {
        PartialSums& sums = partial[begin / grain];
        for (int y = int(begin); y < int(end); ++y) {
            for (int x = 0; x < size; ++x) {
                size_t index = size_t(y) * size_t(size) + size_t(x);
                if (!seen[index]) continue;
                const LayerHit& hit = hits[index];
                glm::vec3 c = shade(field, hit.texel, depthTexels, scene.towardLight);
                for (int k = 0; k < 3; ++k) {
                    metrics.colour.at(x, y, k) = c[k];
                    double e = double(c[k]) - double(metrics.reference.at(x, y, k));
                    sums.colourSquared += e * e / 3.0;
                }
                sums.texelError += double(glm::length(hit.texel - exact[index].texel));
                sums.depthError += std::abs(double(hit.depth) - double(exact[index].depth));
                sums.fetches += hit.fetches;
                sums.fetchesExact += exact[index].fetches;
                ++sums.pixels;
            }
        }
    });
    PartialSums total;
    for (const PartialSums& p : partial) {
        total.texelError += p.texelError;
        total.depthError += p.depthError;
        total.colourSquared += p.colourSquared;
        total.fetches += p.fetches;
        total.fetchesExact += p.fetchesExact;
        total.pixels += p.pixels;
    }
    if (total.pixels > 0) {
        double n = double(total.pixels);
        metrics.meanTexelError = total.texelError / n;
        metrics.meanDepthErrorMeshUnits = total.depthError / n * scene.heightScaleMeshUnits;
        metrics.colourRmse = std::sqrt(total.colourSquared / n);
        metrics.fetchesPerPixel = total.fetches / n;
        metrics.fetchesPerPixelExact = total.fetchesExact / n;
    }
    metrics.pixels = total.pixels;
    return metrics;
}

} // namespace meso
