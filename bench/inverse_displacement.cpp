// bench_inverse_displacement: every per-pixel inverse-displacement method against the exact
// intersection of the same height field, on the CPU reference marchers (height_march.h), over
// fixed views of the tiled plane (frontal, oblique, grazing) and five height maps (smooth bumps,
// sharp step, thin spikes, procedural bricks, data/sample/bricks_height.png), at the step
// budgets of the GPU suite (inverse_displacement_table.h) and 256. Prints one aligned line per
// method and budget; with --docs ROOT it also rewrites the "## Inverse displacement (CPU
// reference marchers)" section of ROOT/docs/PERFORMANCE.md and the image grid
// ROOT/docs/images/inverse_displacement_grid.png (rows: exact, parallax, steep, pom, relief at
// 16 steps, maxmip; columns: frontal, oblique, grazing; sample bricks map). The GPU figures come
// from `meso bench inverse-displacement`.
//
//   build/bin/bench_inverse_displacement [--docs .] [--size 128]
#include <meso/core/image.h>
#include <meso_support/core/markdown_section.h>
#include <meso_support/core/text_table.h>
#include <meso/displace/height_march.h>
#include <meso_support/displace/inverse_displacement_eval.h>
#include <meso_support/displace/inverse_displacement_table.h>
#include <meso_support/displace/test_height_maps.h>
#include <meso/io/image/image_io.h>

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

using namespace meso;

namespace {

struct Map {
    std::string name;
    Image image;
};

struct Row {
    DisplaceVariant variant;
    double texelError[3] = {0, 0, 0}; // per view, mean over maps
    double texelErrorPerMap[8] = {0}; // oblique and grazing, per map
    double texelErrorAll = 0, depthError = 0, colourRmse = 0, fetches = 0, ms = 0;
};

std::string fixed(double value, int decimals) { return fmt::format("{:.{}f}", value, decimals); }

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

    std::vector<int> budgets = defaultStepBudgets();
    budgets.push_back(256);
    const std::vector<DisplaceVariant> variants = displaceVariants(
        {DisplaceTechnique::kParallax, DisplaceTechnique::kSteep, DisplaceTechnique::kPom,
         DisplaceTechnique::kRelief, DisplaceTechnique::kMaxMip},
        budgets);

    double loadBefore[1] = {0};
    getloadavg(loadBefore, 1);
    std::vector<Row> rows;
    const std::vector<std::string> gridRows{"parallax", "steep@16", "pom@16", "relief@16",
                                            "maxmip"};
    std::vector<std::vector<Image>> gridImages(gridRows.size() + 1,
                                               std::vector<Image>(views.size()));
    for (const DisplaceVariant& variant : variants) {
        Row row;
        row.variant = variant;
        const MarchMethod method{variant.technique, std::max(variant.maxSteps, 1)};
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
                        if (gridRows[g] == variant.label()) gridImages[g + 1][v] = metrics.colour;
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
        if (r.variant.label() == "pom@64") pom64 = &r;

    TextTable table;
    table.header = {"method@max steps",
                    "texel err frontal",
                    "oblique",
                    "grazing",
                    "mean",
                    "depth err (mesh units)",
                    "colour RMSE",
                    "fetches/pixel",
                    "fetches / pom@64",
                    "CPU ms/frame",
                    "time / pom@64"};
    for (const Row& r : rows)
        table.rows.push_back(
            {r.variant.label(), fixed(r.texelError[0], 3), fixed(r.texelError[1], 3),
             fixed(r.texelError[2], 3), fixed(r.texelErrorAll, 3), fixed(r.depthError, 5),
             fixed(r.colourRmse, 4), fixed(r.fetches, 1), fixed(r.fetches / pom64->fetches, 2),
             fixed(r.ms, 2), fixed(r.ms / pom64->ms, 2)});
    std::fputs(table.aligned().c_str(), stdout);

    TextTable perMap;
    perMap.header = {"method@max steps"};
    for (const Map& m : maps) perMap.header.push_back(m.name);
    for (const Row& r : rows) {
        if (r.variant.maxSteps != 64 && r.variant.maxSteps != 0) continue;
        perMap.rows.push_back({r.variant.label()});
        for (size_t m = 0; m < maps.size(); ++m)
            perMap.rows.back().push_back(fixed(r.texelErrorPerMap[m], 3));
    }

    // The budget at which each linear-search method first reaches a mean error of 0.5 texel.
    std::string budgetLines;
    for (auto technique :
         {DisplaceTechnique::kSteep, DisplaceTechnique::kPom, DisplaceTechnique::kRelief}) {
        std::vector<BudgetError> errors;
        for (const Row& r : rows)
            if (r.variant.technique == technique)
                errors.push_back({r.variant.maxSteps, r.texelErrorAll});
        budgetLines += budgetReachedLine(technique, errors);
    }
    const Row& maxmip = rows.back();
    const std::string goal = maxMipGoalLine(maxmip.texelErrorAll, maxmip.fetches, pom64->fetches);
    std::fputs((budgetLines + goal).c_str(), stdout);

    if (docs.empty()) return 0;

    std::filesystem::create_directories(docs + "/docs/images");
    ImageWriteOptions png;
    png.space = ColorSpace::kSrgb;
    Status written = writeImage(docs + "/docs/images/inverse_displacement_grid.png",
                                imageGrid(gridImages, size, size), png);
    if (!written.ok()) {
        std::fprintf(stderr, "error: %s\n", written.error().message().c_str());
        return 4;
    }

    double loadAfter[1] = {0};
    getloadavg(loadAfter, 1);
    const std::string load =
        fmt::format("load average {:.2f} before the run, {:.2f} after it (`uptime`)", loadBefore[0],
                    loadAfter[0]);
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
        "budget's maximum; the minimum is a quarter of it (by default 32–128). Texel and depth "
        "errors are means over all pixels that see the plane, then over maps; fetches count "
        "texture-fetch instructions as the GPU issues them (one per bilinear sample, max-mipmap "
        "node, or textureGather of a cell), of the march alone: unlike the GPU table's, they leave "
        "out the shading's fetch. Times are CPU times of the reference marchers on "
        "this machine, all threads, compared as ratios to `pom@64` in the same run: they rank "
        "the methods' work, they are not GPU frame times; " +
        load +
        ".\n\n"
        "Command: `build/bin/bench_inverse_displacement --docs .`\n\n" +
        table.markdown() + "\nMean texel error per height map (oblique and grazing views):\n\n" +
        perMap.markdown() + "\n" + budgetLines + goal +
        "\nImage grid (`docs/images/inverse_displacement_grid.png`), sample bricks map, columns "
        "frontal / oblique / grazing, rows: exact, parallax, steep@16, pom@16, relief@16, "
        "maxmip:\n\n![inverse displacement grid](images/inverse_displacement_grid.png)\n";
    Status saved = replaceMarkdownSectionInFile(
        docs + "/docs/PERFORMANCE.md", "## Inverse displacement (CPU reference marchers)", section);
    if (!saved.ok()) {
        std::fprintf(stderr, "error: %s\n", saved.error().message().c_str());
        return 4;
    }
    return 0;
}
