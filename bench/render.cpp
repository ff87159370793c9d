// bench_render: ms per frame of every technique at 1280×720 (or --size WxH) on the headless
// context, as a ratio to `phong` measured in the same run. Scene: data/sample/sphere.obj with
// MikkTSpace tangents, the bricks height map and a normal map made from it (central
// differences), one point light. Each technique draws --frames frames after 3 warm-up frames;
// the figure is the median wall time from draw to glFinish (timer queries are printed too, but
// llvmpipe rasterizes outside them).
#include <meso/core/image.h>
#include <meso/io/image/image_io.h>
#include <meso/render/offscreen.h>
#include <meso/render/technique_registry.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace meso;
using namespace meso::render;

namespace {

Image normalsFromHeights(const Image& h, float strength) {
    const int w = h.width(), ht = h.height();
    Image out(w, ht, 3);
    for (int y = 0; y < ht; ++y)
        for (int x = 0; x < w; ++x) {
            const float du =
                (h.at((x + 1) % w, y, 0) - h.at((x + w - 1) % w, y, 0)) * 0.5f * float(w);
            const float dv =
                (h.at(x, (y + ht - 1) % ht, 0) - h.at(x, (y + 1) % ht, 0)) * 0.5f * float(ht);
            glm::vec3 n = glm::normalize(glm::vec3(-strength * du, -strength * dv, 1.0f));
            for (int c = 0; c < 3; ++c) out.at(x, y, c) = n[c] * 0.5f + 0.5f;
        }
    return out;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    int width = 1280, height = 720, frames = 20;
    for (int i = 1; i + 1 < argc; ++i) {
        if (!std::strcmp(argv[i], "--size")) std::sscanf(argv[i + 1], "%dx%d", &width, &height);
        if (!std::strcmp(argv[i], "--frames")) frames = std::atoi(argv[i + 1]);
    }
    SceneDescription d;
    d.meshPath = std::string(MESO_SOURCE_DIR) + "/data/sample/sphere.obj";
    d.mapPaths[int(MapSlot::kHeight)] =
        std::string(MESO_SOURCE_DIR) + "/data/sample/bricks_height.png";
    d.width = width, d.height = height;
    d.material.heightScale = 0.01f;
    SceneNeeds needs{true, true, {}};
    Result<LoadedScene> scene = loadScene(d, needs);
    if (!scene) {
        std::fprintf(stderr, "error: %s\n", scene.error().message().c_str());
        return 1;
    }
    scene->maps[int(MapSlot::kNormal)] =
        normalsFromHeights(*scene->maps[int(MapSlot::kHeight)], 0.01f);
    std::printf("%-16s %11s %12s %14s %10s\n", "technique", "size", "ms/frame", "timer ms",
                "vs phong");
    double phongMs = 0;
    std::vector<std::string> names = techniqueNames();
    std::stable_partition(names.begin(), names.end(),
                          [](const std::string& n) { return n == "phong"; });
    for (const std::string& name : names) {
        std::unique_ptr<Technique> t = createTechnique(name).value();
        const TechniqueBlock values = *techniqueValues(t->info(), {});
        scene->description.technique = name;
        Result<OffscreenResult> r = renderOffscreen(*scene, *t, values, {frames + 3, true});
        if (!r) {
            std::printf("%-16s %s\n", name.c_str(), r.error().message().c_str());
            continue;
        }
        std::vector<double> wall(r->frameMilliseconds.begin() + 3, r->frameMilliseconds.end());
        std::vector<double> gpu(r->gpuTimerMilliseconds.begin() + 3, r->gpuTimerMilliseconds.end());
        const double ms = median(wall);
        if (name == "phong") phongMs = ms;
        std::printf("%-16s %5dx%-5d %12.2f %14.2f %10.2f\n", name.c_str(), width, height, ms,
                    median(gpu), phongMs > 0 ? ms / phongMs : 0.0);
    }
    Result<HeadlessContext*> context = headlessContext(GlProfile::kCore45);
    if (context)
        std::printf("context: %s, %s, %s\n", (*context)->info().platform.c_str(),
                    (*context)->info().renderer.c_str(), (*context)->info().version.c_str());
    return 0;
}
