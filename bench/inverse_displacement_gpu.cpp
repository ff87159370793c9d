// bench_inverse_displacement_gpu: every displacement technique rendered by the OpenGL renderer
// and judged against `ground-truth` (the height field as real geometry, two vertices per
// texel): a plane seen frontal, oblique and grazing, and a curved cylinder patch seen with its
// silhouettes, with five height maps, for every technique and several step budgets. Reports
// mean texture-coordinate error (texels), depth error (mesh units), colour RMSE, silhouette
// error (pixels), texture fetches per pixel (the instrumented shader variants' atomic counter)
// and ms per frame (wall time, draw to glFinish), as ratios to pom@64 of the same run. With
// --docs ROOT it rewrites "## Inverse displacement" in ROOT/docs/PERFORMANCE.md and writes the
// grid ROOT/docs/images/inverse_displacement_gpu_grid.png.
//
//   build/bin/bench_inverse_displacement_gpu [--docs .] [--size 128]
#include <meso/core/atomic_file.h>
#include <meso/displace/ground_truth_mesh.h>
#include <meso/displace/test_height_maps.h>
#include <meso/io/image_io.h>
#include <meso/render/offscreen.h>
#include <meso/render/technique_registry.h>
#include <meso/render/techniques/techniques.h>

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace meso;

namespace {

const glm::vec3 kBackground{7.0f};

struct View {
    std::string name;
    bool cylinder;
    glm::vec3 eye;
};

struct Variant {
    std::string technique;
    int maxSteps = 0; // 0: the technique has no budget
    std::string label() const {
        return maxSteps ? fmt::format("{}@{}", technique, maxSteps) : technique;
    }
    float baseHeight() const { return technique == "shell" ? 0.0f : 1.0f; }
};

struct Metrics {
    double texelError = 0, depthError = 0, colourRmse = 0, silhouette = 0, fetches = 0, ms = 0;
    int samples = 0;
};

render::LoadedScene makeScene(const Image& height, const View& view, int size) {
    render::LoadedScene scene;
    const int cells = std::max(4, height.width() / 4); // ground truth: 8 segments per edge
    scene.mesh = view.cylinder ? makeBaseMesh(cylinderSurface(0.6f, 2.2f, 1.0f), cells)
                               : makeBaseMesh(planeSurface(1.0f), cells);
    scene.radius = 0.8f;
    scene.maps[int(render::MapSlot::kHeight)] = height;
    render::SceneDescription& d = scene.description;
    d.width = d.height = size;
    d.camera.lookAt = true;
    d.camera.eye = view.eye;
    d.camera.target = glm::vec3(0.0f, 0.0f, view.cylinder ? -0.2f : 0.0f);
    d.camera.up = glm::vec3(0, 1, 0);
    d.background = kBackground;
    d.light.placed = true;
    d.light.positionWorld = glm::vec3(-1.0f, 1.5f, 2.0f);
    d.material.heightScale = 0.06f;
    d.material.specular = glm::vec3(0.0f);
    return scene;
}

struct Frame {
    Image image;
    double ms = 0;
    double fetches = 0;
};

Frame draw(const render::LoadedScene& scene, render::Technique& technique,
           std::map<std::string, float> parameters, bool timing, unsigned counter) {
    Frame frame;
    auto values = render::techniqueValues(technique.info(), parameters);
    if (!values) {
        std::fprintf(stderr, "error: %s\n", values.error().message().c_str());
        std::exit(1);
    }
    if (counter) {
        const GLuint zero = 0;
        glNamedBufferSubData(counter, 0, sizeof(zero), &zero);
        glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, render::kCounterFetches, counter);
    }
    render::OffscreenOptions options;
    options.frames = timing ? 5 : 1;
    options.timing = timing;
    auto result = render::renderOffscreen(scene, technique, *values, options);
    if (!result) {
        std::fprintf(stderr, "error: %s\n", result.error().message().c_str());
        std::exit(1);
    }
    frame.image = std::move(result->image);
    if (timing) {
        std::vector<double> ms = result->frameMilliseconds;
        std::sort(ms.begin(), ms.end());
        frame.ms = ms[ms.size() / 2];
    }
    if (counter) {
        GLuint count = 0;
        glGetNamedBufferSubData(counter, 0, sizeof(count), &count);
        frame.fetches = double(count);
    }
    return frame;
}

bool covered(const Image& image, int x, int y) { return image.at(x, y, 0) < 2.0f; }

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string replaceSection(const std::string& doc, const std::string& heading,
                           const std::string& section) {
    size_t start = doc.find(heading + "\n");
    if (start == std::string::npos) return doc + (doc.empty() ? "" : "\n") + section;
    size_t end = doc.find("\n## ", start + heading.size());
    return doc.substr(0, start) + section + (end == std::string::npos ? "" : doc.substr(end + 1));
}

} // namespace

int main(int argc, char** argv) {
    std::string docs;
    int size = 128;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--docs") && i + 1 < argc)
            docs = argv[++i];
        else if (!std::strcmp(argv[i], "--size") && i + 1 < argc)
            size = std::atoi(argv[++i]);
        else {
            std::fprintf(stderr,
                         "usage: bench_inverse_displacement_gpu [--docs ROOT] [--size N]\n");
            return 2;
        }
    }
    auto context = render::headlessContext(render::GlProfile::kCore45);
    if (!context) {
        std::fprintf(stderr, "error: %s\n", context.error().message().c_str());
        return 5;
    }
    GLuint counter = 0;
    glCreateBuffers(1, &counter);
    glNamedBufferStorage(counter, sizeof(GLuint), nullptr, GL_DYNAMIC_STORAGE_BIT);

    std::vector<std::pair<std::string, Image>> maps;
    for (const std::string& name : testHeightMapNames())
        maps.push_back({name, makeTestHeightMap(*testHeightMapFromName(name), 64)});
    {
        auto loaded = readImage(std::string(MESO_SOURCE_DIR) + "/data/sample/bricks_height.png");
        if (!loaded) {
            std::fprintf(stderr, "error: %s\n", loaded.error().message().c_str());
            return 3;
        }
        maps.push_back({"sample-bricks", loaded->image.channel(0)});
    }
    const std::vector<View> views{{"frontal", false, {0.0f, 0.0f, 1.5f}},
                                  {"oblique", false, {0.6f, -0.75f, 1.05f}},
                                  {"grazing", false, {0.45f, -1.35f, 0.42f}},
                                  {"silhouette", true, {0.0f, -0.35f, 1.4f}}};
    std::vector<Variant> variants{{"parallax"}};
    for (const char* t : {"steep", "pom", "relief"})
        for (int steps : {8, 16, 32, 64, 128}) variants.push_back({t, steps});
    variants.push_back({"maxmip"});
    variants.push_back({"tessellation"});
    variants.push_back({"shell", 64});

    std::map<std::string, Metrics> totals;
    const std::vector<std::string> gridRows{"ground-truth", "parallax", "steep@32",     "pom@32",
                                            "relief@32",    "maxmip",   "tessellation", "shell@64"};
    std::map<std::string, std::vector<Image>> grid;
    for (const auto& [mapName, map] : maps) {
        for (const View& view : views) {
            render::LoadedScene scene = makeScene(map, view, size);
            auto truthTechnique = render::createTechnique("ground-truth");
            Frame truth[2][2]; // [base height 0 / 1][colour / hit]
            for (int base = 0; base < 2; ++base)
                for (int output = 0; output < 2; ++output)
                    truth[base][output] = draw(
                        scene, **truthTechnique,
                        {{"checker", 1}, {"output", float(output)}, {"base-height", float(base)}},
                        false, 0);
            if (mapName == "sample-bricks") grid["ground-truth"].push_back(truth[1][0].image);
            for (const Variant& v : variants) {
                std::map<std::string, float> p{{"checker", 1}, {"base-height", v.baseHeight()}};
                if (v.maxSteps) {
                    p["max-steps"] = float(v.maxSteps);
                    p["min-steps"] = float(std::max(1, v.maxSteps / 4));
                }
                auto technique = render::createTechnique(v.technique);
                Frame colour = draw(scene, **technique, p, true, 0);
                p["output"] = 1;
                Frame hit = draw(scene, **technique, p, false, 0);
                auto counting = render::makeFetchCountingTechnique(v.technique);
                double fetches = 0;
                if (counting) fetches = draw(scene, *counting, p, false, counter).fetches;
                const Frame& tc = truth[int(v.baseHeight())][0];
                const Frame& th = truth[int(v.baseHeight())][1];
                double texel = 0, depth = 0, colourSq = 0;
                int both = 0, xorCount = 0, edge = 0, coveredPixels = 0;
                const int w = map.width();
                for (int y = 0; y < size; ++y) {
                    for (int x = 0; x < size; ++x) {
                        bool a = covered(hit.image, x, y), b = covered(th.image, x, y);
                        xorCount += a != b;
                        coveredPixels += a;
                        if (b && x > 0 && !covered(th.image, x - 1, y)) ++edge;
                        if (b && x + 1 < size && !covered(th.image, x + 1, y)) ++edge;
                        if (!a || !b) continue;
                        const float* m = hit.image.pixel(x, y);
                        const float* t = th.image.pixel(x, y);
                        // Inside the tile only: past the plane's edge the per-pixel methods
                        // wrap, the geometry ends.
                        if (t[0] < 0.06f || t[0] > 0.94f || t[1] < 0.06f || t[1] > 0.94f) continue;
                        double dx = (m[0] - t[0]) * w, dy = (m[1] - t[1]) * w;
                        texel += std::sqrt(dx * dx + dy * dy);
                        depth += std::abs(m[2] - t[2]) * scene.description.material.heightScale;
                        for (int k = 0; k < 3; ++k) {
                            double e = colour.image.at(x, y, k) - tc.image.at(x, y, k);
                            colourSq += e * e / 3.0;
                        }
                        ++both;
                    }
                }
                Metrics& total = totals[v.label()];
                total.texelError += both ? texel / both : 0;
                total.depthError += both ? depth / both : 0;
                total.colourRmse += both ? std::sqrt(colourSq / both) : 0;
                // Silhouette error: differing coverage per silhouette pixel (rows' edges), i.e.
                // how many pixels the outline is off on average; on the cylinder view only.
                if (view.cylinder) total.silhouette += edge ? double(xorCount) / edge : 0;
                total.fetches += coveredPixels ? fetches / coveredPixels : 0;
                total.ms += colour.ms;
                ++total.samples;
                if (mapName == "sample-bricks")
                    for (const std::string& row : gridRows)
                        if (row == v.label()) grid[row].push_back(colour.image);
            }
            std::fprintf(stderr, "%s %s done\n", mapName.c_str(), view.name.c_str());
        }
    }

    const Metrics pom64 = totals["pom@64"];
    const double pomFetches = pom64.fetches / pom64.samples, pomMs = pom64.ms / pom64.samples;
    std::string table =
        "| technique@max steps | texel error | depth error (mesh units) | colour "
        "RMSE | silhouette error (px) | fetches/pixel | fetches / pom@64 | ms/frame "
        "| time / pom@64 |\n|---|---|---|---|---|---|---|---|---|\n";
    fmt::print("{:<16} {:>8} {:>9} {:>7} {:>7} {:>8} {:>7} {:>8} {:>7}\n", "technique", "texel",
               "depth", "rmse", "silh", "fetches", "/pom64", "ms", "/pom64");
    const int viewsPerMap = int(views.size());
    for (const Variant& v : variants) {
        const Metrics& m = totals[v.label()];
        const double n = m.samples, fetches = m.fetches / n, ms = m.ms / n;
        const double silhouette = m.silhouette / (n / viewsPerMap);
        std::string fetchText = v.technique == "tessellation" || v.technique == "shell"
                                    ? std::string("–")
                                    : fmt::format("{:.1f}", fetches);
        std::string fetchRatio =
            fetchText == "–" ? "–" : fmt::format("{:.2f}", fetches / pomFetches);
        fmt::print("{:<16} {:>8.3f} {:>9.5f} {:>7.4f} {:>7.2f} {:>8} {:>7} {:>8.2f} {:>7.2f}\n",
                   v.label(), m.texelError / n, m.depthError / n, m.colourRmse / n, silhouette,
                   fetchText, fetchRatio, ms, ms / pomMs);
        table +=
            fmt::format("| {} | {:.3f} | {:.5f} | {:.4f} | {:.2f} | {} | {} | {:.2f} | {:.2f} |\n",
                        v.label(), m.texelError / n, m.depthError / n, m.colourRmse / n, silhouette,
                        fetchText, fetchRatio, ms, ms / pomMs);
    }
    std::string budgets;
    for (const char* t : {"steep", "pom", "relief"}) {
        int reached = 0;
        for (int steps : {8, 16, 32, 64, 128}) {
            const Metrics& m = totals[fmt::format("{}@{}", t, steps)];
            if (!reached && m.texelError / m.samples < 0.5) reached = steps;
        }
        budgets += reached ? fmt::format("- `{}` reaches a mean error under 0.5 texel at {} max "
                                         "steps.\n",
                                         t, reached)
                           : fmt::format("- `{}` stays above 0.5 texel up to 128 max steps.\n", t);
        if (reached == 8) budgets.back() = ' ', budgets += "(8 is the smallest budget measured.)\n";
    }
    {
        const Metrics& mm = totals["maxmip"];
        const Metrics& sh = totals["shell@64"];
        const double mmError = mm.texelError / mm.samples,
                     mmRatio = mm.fetches / mm.samples / pomFetches;
        const double shellSilhouette = sh.silhouette / (double(sh.samples) / double(views.size()));
        budgets += fmt::format("- `maxmip`: mean error {:.3f} texel with {:.2f} of `pom@64`'s "
                               "fetches per pixel (goal: "
                               "under 0.5 texel with at most a third: {}).\n",
                               mmError, mmRatio,
                               mmError < 0.5 && mmRatio <= 1.0 / 3.0 ? "met" : "not met");
        // The shading's own fetches (the height-field normal), the same in every technique:
        // parallax's count less its single march fetch.
        const Metrics& px = totals["parallax"];
        const double shading = px.fetches / px.samples - 1.0;
        budgets +=
            fmt::format("- Without the {:.0f} shading fetches every technique makes, "
                        "`maxmip` marches with {:.2f} of `pom@64`'s fetches.\n",
                        shading, (mm.fetches / mm.samples - shading) / (pomFetches - shading));
        budgets += fmt::format("- `shell@64`: silhouette error {:.2f} px against `ground-truth` "
                               "(goal: within 1 pixel: {}).\n",
                               shellSilhouette, shellSilhouette <= 1.0 ? "met" : "not met");
    }
    fmt::print("{}", budgets);
    if (docs.empty()) return 0;

    const int rows = int(gridRows.size()), cols = int(views.size());
    Image gridImage(cols * size, rows * size, 3);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols && c < int(grid[gridRows[size_t(r)]].size()); ++c) {
            const Image& image = grid[gridRows[size_t(r)]][size_t(c)];
            for (int y = 0; y < size; ++y)
                for (int x = 0; x < size; ++x)
                    for (int k = 0; k < 3; ++k) {
                        float value = image.at(x, y, k);
                        gridImage.at(c * size + x, r * size + y, k) = value > 2.0f ? 0.0f : value;
                    }
        }
    std::filesystem::create_directories(docs + "/docs/images");
    ImageWriteOptions png;
    png.space = ColorSpace::kSrgb;
    if (Status s =
            writeImage(docs + "/docs/images/inverse_displacement_gpu_grid.png", gridImage, png);
        !s) {
        std::fprintf(stderr, "error: %s\n", s.error().message().c_str());
        return 4;
    }
    std::string section =
        "## Inverse displacement\n\n"
        "Every displacement technique rendered by the renderer on this machine's OpenGL (" +
        std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) +
        "), judged against `ground-truth`, the same height field as real geometry (two vertices "
        "per texel, tessellated on the GPU). " +
        fmt::format("{0}×{0}", size) +
        " pixels; views: a plane frontal, oblique and grazing, and a cylinder patch (radius 0.6, "
        "126° of arc) whose sides are silhouettes; height maps bumps, step, spikes, bricks (64²) "
        "and sample-bricks (`data/sample/bricks_height.png`, 256²), layer depth 0.06 mesh units "
        "over a plane one unit wide. Per-pixel methods and tessellation put the layer below the "
        "mesh (base height 1), shell above it (base height 0), each against the ground truth of "
        "the same convention. Texel and depth errors compare the hit buffers (`--param output=1`) "
        "over pixels both cover, inside the tile; colour RMSE is over the same pixels with the "
        "8-texel checker; silhouette error is the pixels of differing coverage per ground-truth "
        "outline pixel, on the cylinder view; fetches come from the instrumented variants "
        "(`shaders/displace/counting/`, one atomic increment per texture-fetch instruction, "
        "including the four fetches of the height-field normal every technique shades with). "
        "Steps are the adaptive maximum, the minimum a quarter of it. Means over maps and views; "
        "times are wall time per frame (draw to glFinish, median of 5), compared with `pom@64` "
        "of the same run.\n\n"
        "Command: `build/bin/bench_inverse_displacement_gpu --docs ." +
        (size == 128 ? std::string() : fmt::format(" --size {}", size)) + "`\n\n" + table + "\n" +
        budgets +
        "\nImage grid (`docs/images/inverse_displacement_gpu_grid.png`, sample bricks, checker "
        "albedo): columns frontal, oblique, grazing, cylinder silhouette; rows ground-truth, "
        "parallax, steep@32, pom@32, relief@32, maxmip, tessellation, shell@64.\n\n"
        "![inverse displacement grid](images/inverse_displacement_gpu_grid.png)\n";
    std::string path = docs + "/docs/PERFORMANCE.md";
    std::string doc = readFile(path);
    if (doc.empty()) doc = "# Performance\n\n";
    std::string updated = replaceSection(doc, "## Inverse displacement", section);
    if (Status s = writeFileAtomically(path, std::span<const char>(updated.data(), updated.size()));
        !s) {
        std::fprintf(stderr, "error: %s\n", s.error().message().c_str());
        return 4;
    }
    glDeleteBuffers(1, &counter);
    return 0;
}
