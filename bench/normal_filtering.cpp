// bench_normal_filtering: every normal-map filtering method of src/meso/filter/ judged against
// supersampled ground truth, on the CPU (a reference renderer independent of OpenGL, so the
// figures hold on any machine and are the yardstick for the GPU techniques).
//
// Scenes: a glossy bumpy plane receding to the horizon (pixels bucketed by how many texels fall
// in them, 1 to 256), and a bumpy sphere drawn at four distances (1, 4, 16 and 64 texels per
// pixel at its centre). Methods: conventional mip-mapping (box chain, renormalized), Toksvig,
// LEAN, vMF with 1 lobe and with 4 lobes (Han et al. 2007), texture-space lighting (the full-
// resolution map lit into a texture, mip-mapped, sampled), each sampled trilinearly at the
// pixel centre with OpenGL's isotropic LOD. Truth: every pixel lit with n × n stratified
// full-resolution samples over its footprint (n = 2 sqrt(texels per pixel), 2..32), averaged.
//
// Prints per scene and bucket the RMSE of each method against truth (linear radiance) and
// its ratio to conventional mip-mapping, then bytes per texel and ms per frame (median of
// --repeats frames, ratio to conventional mip-mapping measured in the same run).
// Usage: bench_normal_filtering [--quick] [--images DIR] [--repeats N]
// The same comparison with the OpenGL techniques is `meso bench normal-filtering`
// (src/meso_support/render/normal_filtering_comparison.h). The renderer itself is
// src/meso_support/filter/reference_renderer.h, with its tests beside it.
#include <meso_support/filter/reference_renderer.h>

#include <meso/core/image.h>
#include <meso/core/parallel.h>
#include <meso/io/image/image_io.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace {

using namespace meso;
using namespace meso::reference;

// Tone map for viewing: clamp to [0, 1] (the material keeps radiance mostly below 1).
Image toDisplay(const Image& radiance) {
    Image out(radiance.width(), radiance.height(), 3);
    for (size_t i = 0; i < radiance.pixelCount(); ++i)
        for (int k = 0; k < 3; ++k)
            out.data()[i * 3 + size_t(k)] = std::clamp(radiance.data()[i], 0.0f, 1.0f);
    return out;
}

Image sideBySide(const std::vector<const Image*>& images, int gap) {
    int w = 0;
    for (const Image* im : images) w += im->width() + gap;
    w -= gap;
    Image out(w, images[0]->height(), 3);
    for (float& v : out.values()) v = 1;
    int x0 = 0;
    for (const Image* im : images) {
        for (int y = 0; y < im->height(); ++y)
            for (int x = 0; x < im->width(); ++x)
                for (int k = 0; k < 3; ++k) out.at(x0 + x, y, k) = im->at(x, y, k);
        x0 += im->width() + gap;
    }
    return out;
}

double milliseconds(const std::function<void()>& work, int repeats) {
    std::vector<double> times;
    for (int i = 0; i < repeats; ++i) {
        const auto start = std::chrono::steady_clock::now();
        work();
        times.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    bool quick = false;
    int repeats = 3;
    std::string imageDir;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--quick"))
            quick = true;
        else if (!std::strcmp(argv[i], "--images") && i + 1 < argc)
            imageDir = argv[++i];
        else if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc)
            repeats = std::max(1, std::atoi(argv[++i]));
        else {
            std::fprintf(stderr,
                         "usage: bench_normal_filtering [--quick] [--images DIR] [--repeats N]\n");
            return 2;
        }
    }
    const Material material;
    std::printf("normal-map filtering vs supersampled truth (CPU reference renderer, %d threads)\n",
                activeThreadCount());
    std::printf("material: Blinn-Phong s = %.0f, ks = %.2f, kd = %.2f; RMSE of linear radiance\n\n",
                material.exponent, material.specular, material.diffuse);

    const Chains plane = buildChains(bumpNormals(512, 512, 4, 40, 1));
    const Chains sphere = buildChains(bumpNormals(1024, 512, 16, 120, 2));

    struct Case {
        Scene scene;
        const Chains* chains;
        std::vector<Bucket> buckets;
        std::string label;
    };
    std::vector<Case> cases;
    const int planeW = quick ? 160 : 320, planeH = quick ? 100 : 200;
    cases.push_back({planeScene(planeW, planeH),
                     &plane,
                     {{"1-4", 0.5, 4}, {"4-16", 4, 16}, {"16-64", 16, 64}, {"64-256", 64, 256}},
                     "plane"});
    // Sphere: texel spacing at the centre (equator, facing the camera) is 2π / 1024 of the unit
    // radius, so k texels across a pixel need 2 / (k 2π / 1024) pixels across the sphere.
    for (int k : {1, 2, 4, 8}) {
        if (quick && k == 1) continue;
        const int across = int(std::lround(2.0 / (k * 2 * std::numbers::pi / 1024)));
        cases.push_back({sphereScene(across),
                         &sphere,
                         {{"all", 0, 1e30}},
                         "sphere " + std::to_string(k * k) + " tpp"});
    }

    std::printf("%-16s %-7s %7s", "scene", "texels", "pixels");
    for (Method m : kMethods) std::printf(" %10s", methodName(m));
    std::printf("   %s\n", "mip/vmf-4  mip/lean  toksvig/vmf-4  toksvig/lean");
    for (Case& c : cases) {
        const auto fp = footprints(c.scene, c.chains->normals.width, c.chains->normals.height);
        const Image truth = renderTruth(c.scene, *c.chains, material, fp);
        std::vector<Image> images;
        for (Method m : kMethods) images.push_back(renderCpu(m, c.scene, *c.chains, material, fp));
        for (const Bucket& b : c.buckets) {
            size_t count = 0;
            std::vector<double> errors;
            for (const Image& im : images)
                errors.push_back(rmse(im, truth, fp, b.lo, b.hi, c.scene, count));
            if (!count) continue;
            std::printf("%-16s %-7s %7zu", c.label.c_str(), b.label.c_str(), count);
            for (double e : errors) std::printf(" %10.5f", e);
            std::printf("   %9.2f %9.2f %14.2f %13.2f\n", errors[0] / errors[4],
                        errors[0] / errors[2], errors[1] / errors[4], errors[1] / errors[2]);
        }
        if (!imageDir.empty()) {
            const Image t = toDisplay(truth), v = toDisplay(images[4]), n = toDisplay(images[0]);
            std::string stem = c.label;
            std::replace(stem.begin(), stem.end(), ' ', '_');
            ImageWriteOptions o;
            o.space = ColorSpace::kSrgb;
            (void)writeImage(imageDir + "/normal_filtering_" + stem + ".png",
                             sideBySide({&t, &v, &n}, 4), o);
            std::vector<Image> all{toDisplay(truth)};
            for (const Image& im : images) all.push_back(toDisplay(im));
            std::vector<const Image*> pointers;
            for (const Image& im : all) pointers.push_back(&im);
            (void)writeImage(imageDir + "/normal_filtering_" + stem + "_all.png",
                             sideBySide(pointers, 4), o);
        }
    }

    std::printf("\nbytes per texel (half floats, whole chain x 4/3) and ms per frame\n");
    const Case& timed = cases[0];
    std::printf("timed scene: %s, %dx%d pixels, map %dx%d\n", timed.label.c_str(),
                timed.scene.width, timed.scene.height, timed.chains->normals.width,
                timed.chains->normals.height);
    const auto fp =
        footprints(timed.scene, timed.chains->normals.width, timed.chains->normals.height);
    const double baseline = milliseconds(
        [&] { (void)renderCpu(Method::kNaive, timed.scene, *timed.chains, material, fp); },
        repeats);
    std::printf("%-12s %8s %10s %8s\n", "method", "bytes", "ms/frame", "ratio");
    for (Method m : kMethods) {
        const double ms =
            m == Method::kNaive
                ? baseline
                : milliseconds(
                      [&] { (void)renderCpu(m, timed.scene, *timed.chains, material, fp); },
                      repeats);
        std::printf("%-12s %8.1f %10.2f %8.2f\n", methodName(m), bytesPerTexel(m), ms,
                    ms / baseline);
    }
    const double truthMs =
        milliseconds([&] { (void)renderTruth(timed.scene, *timed.chains, material, fp); }, 1);
    std::printf("%-12s %8.1f %10.2f %8.2f\n", "supersampled", 3 * 2.0, truthMs, truthMs / baseline);
    return 0;
}
