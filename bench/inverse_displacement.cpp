// bench_inverse_displacement: every per-pixel inverse-displacement method against the exact
// intersection of the same height field, on the CPU reference marchers (height_march.h), over
// fixed views of the tiled plane (frontal, oblique, grazing) and five height maps (smooth bumps,
// sharp step, thin spikes, procedural bricks, data/sample/bricks_height.png), at several step
// budgets. Prints one aligned line per method and budget; with --docs ROOT it also rewrites the
// "## Inverse displacement" section of ROOT/docs/PERFORMANCE.md and the image grid
// ROOT/docs/images/inverse_displacement_grid.png (rows: exact, parallax, steep, pom, relief,
// maxmip at 16 steps; columns: frontal, oblique, grazing; sample bricks map).
//
//   build/bin/bench_inverse_displacement [--docs .] [--size 128]
#include <meso/core/atomic_file.h>
#include <meso/core/image.h>
#include <meso/displace/height_march.h>
#include <meso/displace/inverse_displacement_eval.h>
#include <meso/displace/test_height_maps.h>
#include <meso/io/image_io.h>

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace meso;

namespace {

struct Map {
    std::string name;
    Image image;
};

struct Row {
    MarchMethod method;
    std::string label;
    double texelError[3] = {0, 0, 0}; // per view, mean over maps
    double texelErrorPerMap[8] = {0}; // oblique and grazing, per map
    double texelErrorAll = 0, depthError = 0, colourRmse = 0, fetches = 0, ms = 0;
};

std::string label(const MarchMethod& m) {
    std::string name = displaceTechniqueName(m.technique);
    if (m.technique == DisplaceTechnique::kParallax || m.technique == DisplaceTechnique::kMaxMip)
        return name;
    return fmt::format("{}@{}", name, m.maxSteps);
}

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Replaces the section that starts with `heading` (up to the next "\n## ") or appends it.
std::string replaceSection(const std::string& doc, const std::string& heading,
                           const std::string& section) {
    size_t start = doc.find(heading + "\n");
    if (start == std::string::npos)
        return doc + (doc.empty() || doc.back() == '\n' ? "" : "\n") + (doc.empty() ? "" : "\n") +
               section;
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
            std::fprintf(stderr, "usage: bench_inverse_displacement [--docs ROOT] [--size N]\n");
            return 2;
        }
    }

    std::vector<Map> maps;
    for (const std::string& name : testHeightMapNames())
        maps.push_back({name, makeTestHeightMap(*testHeightMapFromName(name), 256)});
    {
        std::string path = std::string(MESO_SOURCE_DIR) + "/data/sample/bricks_height.png";
        Result<LoadedImage> loaded = readImage(path);
        if (!loaded.ok()) {
            std::fprintf(stderr, "error: %s\n", loaded.error().message().c_str());
            return 3;
        }
        maps.push_back({"sample-bricks", loaded->image.channel(0)});
    }
    const std::vector<PlaneView> views{{"frontal", 0.0f}, {"oblique", 45.0f}, {"grazing", 75.0f}};
    PlaneScene scene;
    scene.imageSize = size;

    std::vector<MarchMethod> methods{{DisplaceTechnique::kParallax, 1}};
    for (auto technique :
         {DisplaceTechnique::kSteep, DisplaceTechnique::kPom, DisplaceTechnique::kRelief})
        for (int steps : {8, 16, 32, 64, 128, 256}) methods.push_back({technique, steps});
    methods.push_back({DisplaceTechnique::kMaxMip, 1});

    std::vector<Row> rows;
    const std::vector<std::string> gridRows{"parallax", "steep@16", "pom@16", "relief@16",
                                            "maxmip"};
    std::vector<std::vector<Image>> gridImages(gridRows.size() + 1,
                                               std::vector<Image>(views.size()));
    for (const MarchMethod& method : methods) {
        Row row;
        row.method = method;
        row.label = label(method);
        int evaluations = 0;
        for (size_t m = 0; m < maps.size(); ++m) {
            HeightField field{&maps[m].image, HeightWrap::kRepeat};
            MaxMipmap mips = buildMaxMipmap(field);
            for (size_t v = 0; v < views.size(); ++v) {
                MethodMetrics metrics = evaluateOnPlane(field, mips, method, views[v], scene);
                row.texelError[v] += metrics.meanTexelError / double(maps.size());
                if (v > 0) row.texelErrorPerMap[m] += metrics.meanTexelError / 2.0;
                row.texelErrorAll += metrics.meanTexelError;
                row.depthError += metrics.meanDepthErrorMeshUnits;
                row.colourRmse += metrics.colourRmse;
                row.fetches += metrics.fetchesPerPixel;
                row.ms += metrics.milliseconds;
                ++evaluations;
                if (maps[m].name == "sample-bricks") {
                    for (size_t g = 0; g < gridRows.size(); ++g)
                        if (gridRows[g] == row.label) gridImages[g + 1][v] = metrics.colour;
                    gridImages[0][v] = metrics.reference;
                }
            }
        }
        row.texelErrorAll /= evaluations;
        row.depthError /= evaluations;
        row.colourRmse /= evaluations;
        row.fetches /= evaluations;
        row.ms /= evaluations;
        rows.push_back(row);
    }

    const Row* pom64 = nullptr;
    for (const Row& r : rows)
        if (r.label == "pom@64") pom64 = &r;

    std::string table;
    table += "| method@max steps | texel err frontal | oblique | grazing | mean | depth err "
             "(mesh units) | colour RMSE | fetches/pixel | fetches / pom@64 | CPU ms/frame | "
             "time / pom@64 |\n";
    table += "|---|---|---|---|---|---|---|---|---|---|---|\n";
    fmt::print("{:<14} {:>9} {:>9} {:>9} {:>9} {:>10} {:>8} {:>9} {:>8} {:>9} {:>8}\n", "method",
               "frontal", "oblique", "grazing", "mean", "depth", "rmse", "fetches", "/pom64", "ms",
               "/pom64");
    for (const Row& r : rows) {
        double fetchRatio = r.fetches / pom64->fetches, timeRatio = r.ms / pom64->ms;
        fmt::print("{:<14} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f} {:>10.5f} {:>8.4f} {:>9.1f} "
                   "{:>8.2f} {:>9.2f} {:>8.2f}\n",
                   r.label, r.texelError[0], r.texelError[1], r.texelError[2], r.texelErrorAll,
                   r.depthError, r.colourRmse, r.fetches, fetchRatio, r.ms, timeRatio);
        table +=
            fmt::format("| {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.5f} | {:.4f} | {:.1f} "
                        "| {:.2f} | {:.2f} | {:.2f} |\n",
                        r.label, r.texelError[0], r.texelError[1], r.texelError[2], r.texelErrorAll,
                        r.depthError, r.colourRmse, r.fetches, fetchRatio, r.ms, timeRatio);
    }

    std::string perMap = "| method@max steps |";
    std::string perMapRule = "|---|";
    for (const Map& m : maps) {
        perMap += " " + m.name + " |";
        perMapRule += "---|";
    }
    perMap += "\n" + perMapRule + "\n";
    for (const Row& r : rows) {
        if (r.method.maxSteps != 64 && r.method.technique != DisplaceTechnique::kParallax &&
            r.method.technique != DisplaceTechnique::kMaxMip)
            continue;
        perMap += "| " + r.label + " |";
        for (size_t m = 0; m < maps.size(); ++m)
            perMap += fmt::format(" {:.3f} |", r.texelErrorPerMap[m]);
        perMap += "\n";
    }

    // The budget at which each linear-search method first reaches a mean error of 0.5 texel.
    std::string budgets;
    for (auto technique :
         {DisplaceTechnique::kSteep, DisplaceTechnique::kPom, DisplaceTechnique::kRelief}) {
        int reached = 0;
        for (const Row& r : rows)
            if (r.method.technique == technique && r.texelErrorAll < 0.5 && reached == 0)
                reached = r.method.maxSteps;
        std::string line =
            reached ? fmt::format("- `{}` reaches a mean error under 0.5 texel at {} max steps.\n",
                                  displaceTechniqueName(technique), reached)
                    : fmt::format("- `{}` does not reach 0.5 texel within 256 max steps.\n",
                                  displaceTechniqueName(technique));
        budgets += line;
        fmt::print("{}", line);
    }
    const Row& maxmip = rows.back();
    std::string goal = fmt::format(
        "- `maxmip`: mean error {:.4f} texel with {:.1f} fetches per pixel, {:.2f} of `pom@64`'s "
        "{:.1f} (goal: under 0.5 texel with at most a third of the fetches: {}).\n",
        maxmip.texelErrorAll, maxmip.fetches, maxmip.fetches / pom64->fetches, pom64->fetches,
        maxmip.texelErrorAll < 0.5 && maxmip.fetches <= pom64->fetches / 3.0 ? "met" : "not met");
    fmt::print("{}", goal);

    if (docs.empty()) return 0;

    // The image grid: (1 + techniques) rows × views columns.
    const int cols = int(views.size()), gridHeight = int(gridImages.size());
    Image gridImage(cols * size, gridHeight * size, 3);
    for (int r = 0; r < gridHeight; ++r)
        for (int c = 0; c < cols; ++c)
            if (!gridImages[size_t(r)][size_t(c)].empty())
                for (int y = 0; y < size; ++y)
                    for (int x = 0; x < size; ++x)
                        for (int k = 0; k < 3; ++k)
                            gridImage.at(c * size + x, r * size + y, k) =
                                gridImages[size_t(r)][size_t(c)].at(x, y, k);
    std::filesystem::create_directories(docs + "/docs/images");
    ImageWriteOptions png;
    png.space = ColorSpace::kSrgb;
    Status written =
        writeImage(docs + "/docs/images/inverse_displacement_grid.png", gridImage, png);
    if (!written.ok()) {
        std::fprintf(stderr, "error: %s\n", written.error().message().c_str());
        return 4;
    }

    std::string section =
        "## Inverse displacement (CPU reference marchers)\n\n"
        "Every per-pixel method against the exact first intersection of the same bilinear height "
        "field (`traceExact`, a cell-by-cell DDA with a closed-form patch intersection), on the "
        "CPU reference marchers, which are the GLSL in `shaders/displace/lib/march.glsl` step "
        "for step. A " +
        fmt::format("{0}×{0}", size) +
        " pinhole camera (40° field of view, azimuth 30°) looks at the tiled plane from 1.2 plane "
        "sizes away at 0° (frontal), 45° (oblique) and 75° (grazing); the layer is 0.05 plane "
        "sizes deep (12.8 texels of a 256² map). Five height maps: bumps, step, spikes, bricks "
        "(procedural), sample-bricks (`data/sample/bricks_height.png`). Steps are the adaptive "
        "budget's maximum; the minimum is a quarter of it (the lecture's 32–128). Texel and depth "
        "errors are means over all pixels that see the plane, then over maps; fetches count "
        "texture-fetch instructions as the GPU issues them (one per bilinear sample, max-mipmap "
        "node, or textureGather of a cell). Times are CPU times of the reference marchers on "
        "this machine, all threads, compared as ratios to `pom@64` in the same run: they rank "
        "the methods' work, they are not GPU frame times.\n\n"
        "Command: `build/bin/bench_inverse_displacement --docs .`\n\n" +
        table + "\nMean texel error per height map (oblique and grazing views):\n\n" + perMap +
        "\n" + budgets + goal +
        "\nImage grid (`docs/images/inverse_displacement_grid.png`), sample bricks map, columns "
        "frontal / oblique / grazing, rows: exact, parallax, steep@16, pom@16, relief@16, "
        "maxmip:\n\n![inverse displacement grid](images/inverse_displacement_grid.png)\n";
    std::string path = docs + "/docs/PERFORMANCE.md";
    std::string doc = readFile(path);
    if (doc.empty()) doc = "# Performance\n\n";
    std::string updated =
        replaceSection(doc, "## Inverse displacement (CPU reference marchers)", section);
    Status saved = writeFileAtomically(path, std::span<const char>(updated.data(), updated.size()));
    if (!saved.ok()) {
        std::fprintf(stderr, "error: %s\n", saved.error().message().c_str());
        return 4;
    }
    return 0;
}
