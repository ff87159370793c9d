// meso bench inverse-displacement: every displacement technique rendered at several step
// budgets and judged against `ground-truth` (render/inverse_displacement_bench.h), printed as
// one table; with --docs DIR the table goes into DIR/docs/PERFORMANCE.md's section
// "## Inverse displacement" and the image grid into DIR/docs/images/.
#include "bench_suites.h"

#include <meso_support/core/markdown_section.h>
#include <meso/core/text.h>
#include <meso_support/displace/test_height_maps.h>
#include <meso/io/image/image_io.h>
#include <meso/render/techniques/techniques.h>
#include <meso_support/render/inverse_displacement_bench.h>

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

namespace meso::cli {

namespace {

constexpr const char* kSampleHeightMap = "data/sample/bricks_height.png";
constexpr const char* kGridImage = "docs/images/inverse_displacement_gpu_grid.png";

struct Options {
    int size = 64;
    int mapSize = 64;
    int frames = 5;
    std::string docs;
    std::vector<std::string> techniques{"parallax", "steep",        "pom",  "relief",
                                        "maxmip",   "tessellation", "shell"};
    std::vector<std::string> maps; // empty: the procedural maps and the sample, if found
    std::vector<std::string> heights;
    std::vector<std::string> views{"frontal", "oblique", "grazing", "silhouette"};
    std::vector<int> steps = defaultStepBudgets();
};

// A usage error for `value` not in `choices`, with the nearest choice.
Error unknownName(const std::string& what, const std::string& value,
                  const std::vector<std::string>& choices) {
    std::string best, list;
    size_t bestDistance = 1000;
    for (const std::string& c : choices) {
        list += (list.empty() ? "" : "|") + c;
        if (size_t d = editDistance(c, value); d < bestDistance) bestDistance = d, best = c;
    }
    std::string problem = fmt::format("unknown {} '{}': not one of {}", what, value, list);
    if (bestDistance <= 3) problem += fmt::format("; did you mean '{}'?", best);
    return usageError(problem);
}

Result<render::InverseDisplacementBenchOptions> benchOptions(const Options& o) {
    render::InverseDisplacementBenchOptions bench;
    if (o.size < 8 || o.size > 4096)
        return usageError(fmt::format("--size {} is outside [8, 4096]", o.size));
    if (o.mapSize < 8 || o.mapSize > 4096)
        return usageError(fmt::format("--map-size {} is outside [8, 4096]", o.mapSize));
    bench.size = o.size;
    bench.timedFrames = std::max(1, o.frames);

    std::vector<DisplaceTechnique> techniques;
    std::vector<std::string> benchable;
    for (const std::string& name : displaceTechniqueNames())
        if (name != "ground-truth") benchable.push_back(name);
    for (const std::string& name : o.techniques) {
        auto t = displaceTechniqueFromName(name);
        if (!t || *t == DisplaceTechnique::kGroundTruth)
            return unknownName("technique", name, benchable);
        techniques.push_back(*t);
    }
    for (int s : o.steps)
        if (s < render::kMinStepCount || s > render::kMaxStepCount)
            return usageError(fmt::format("--steps {} is outside [{}, {}]", s,
                                          render::kMinStepCount, render::kMaxStepCount));
    bench.variants = displaceVariants(techniques, o.steps);

    for (const std::string& name : o.views) {
        std::vector<std::string> names;
        const render::DisplacementView* found = nullptr;
        for (const render::DisplacementView& v : render::displacementBenchViews()) {
            names.push_back(v.name);
            if (v.name == name) found = &v;
        }
        if (!found) return unknownName("view", name, names);
        bench.views.push_back(*found);
    }

    const bool defaults = o.maps.empty() && o.heights.empty();
    for (const std::string& name : defaults ? testHeightMapNames() : o.maps) {
        auto kind = testHeightMapFromName(name);
        if (!kind) return unknownName("map", name, testHeightMapNames());
        bench.maps.push_back({name, makeTestHeightMap(*kind, o.mapSize)});
    }
    std::vector<std::string> files = o.heights;
    if (defaults) {
        // The real brick height map, where the project's sample data is.
        const std::string sample =
            (std::filesystem::path(o.docs.empty() ? "." : o.docs) / kSampleHeightMap).string();
        if (std::filesystem::exists(sample))
            files.push_back(sample);
        else
            warn(fmt::format("'{}' not found: measuring the procedural maps only", sample));
    }
    for (const std::string& path : files) {
        auto loaded = readImage(path);
        if (!loaded) return loaded.error();
        const std::string stem = std::filesystem::path(path).stem().string();
        bench.maps.push_back(
            {stem == "bricks_height" ? "sample-bricks" : stem, loaded->image.channel(0)});
    }
    bench.gridVariants = {"parallax", "steep@32",     "pom@32",  "relief@32",
                          "maxmip",   "tessellation", "shell@64"};
    return bench;
}

// The 1-minute load average (other work on the machine inflates the times), or "unknown".
std::string loadAverage() {
    double load[1] = {0};
    return getloadavg(load, 1) == 1 ? fmt::format("{:.2f}", load[0]) : std::string("unknown");
}

// What the command line was, for the docs ("meso bench inverse-displacement --docs .").
std::string commandLine(const Options& o) {
    const Options defaults;
    std::string line = "meso bench inverse-displacement --docs .";
    if (o.size != defaults.size) line += fmt::format(" --size {}", o.size);
    if (o.mapSize != defaults.mapSize) line += fmt::format(" --map-size {}", o.mapSize);
    if (o.frames != defaults.frames) line += fmt::format(" --frames {}", o.frames);
    auto list = [](const auto& values) {
        std::string s;
        for (const auto& v : values) s += (s.empty() ? "" : ",") + fmt::format("{}", v);
        return s;
    };
    if (o.techniques != defaults.techniques) line += " --technique " + list(o.techniques);
    if (!o.maps.empty()) line += " --map " + list(o.maps);
    for (const std::string& h : o.heights) line += " --height " + h;
    if (o.views != defaults.views) line += " --view " + list(o.views);
    if (o.steps != defaults.steps) line += " --steps " + list(o.steps);
    return line;
}

std::string docsSection(const Options& o, const render::InverseDisplacementBenchOptions& bench,
                        const render::InverseDisplacementReport& report, const std::string& table,
                        const std::string& goals, const std::string& load) {
    std::string maps, views, viewText, rows;
    for (const auto& m : bench.maps)
        maps += (maps.empty() ? "" : ", ") +
                fmt::format("{} ({}×{})", m.name, m.heights.width(), m.heights.height());
    for (const auto& v : bench.views) {
        views += (views.empty() ? "" : ", ") + v.name;
        viewText += (viewText.empty() ? "" : ", ") +
                    (v.cylinder ? v.name + " (a cylinder patch of radius 0.6 over 126° of arc, "
                                           "whose sides are silhouettes)"
                                : v.name + " (the plane)");
    }
    for (const auto& r : report.gridRows) rows += (rows.empty() ? "" : ", ") + r;
    return "## Inverse displacement\n\n"
           "Every displacement technique rendered by the renderer on this machine's OpenGL (" +
           report.renderer +
           "), judged against `ground-truth`, the same height field as real geometry (two "
           "vertices per texel, tessellated on the GPU). " +
           fmt::format("{0}×{0}", bench.size) + " pixels; views " + viewText + "; height maps " +
           maps + ", layer depth " + fmt::format("{}", bench.heightScale) +
           " mesh units over a plane one unit wide. Per-pixel methods and tessellation put the "
           "layer below the mesh (base height 1), shell above it (base height 0), each against "
           "the ground truth of the same convention. Texel and depth errors compare the hit "
           "buffers (`--param output=1`) over pixels both cover, inside the tile; colour RMSE is "
           "over the same pixels with the 8-texel checker; silhouette error is the pixels of "
           "differing coverage per ground-truth outline pixel, on the cylinder view (the per-pixel "
           "methods draw the base mesh's outline, so they share one figure; tessellation and "
           "shell move it). Fetches come "
           "from the instrumented variants (`shaders/displace/counting/`): one atomic increment "
           "per texture-fetch instruction a fragment executes — each bilinear height sample of a "
           "march, each max-mipmap node read (texelFetch) and each textureGather of a cell's four "
           "corners, plus the one fetch of the height-gradient texture that shades every "
           "technique's hit — divided by the pixels the technique covers. Steps are the adaptive "
           "maximum, the minimum a quarter of it (at least 1). Means over maps and views; times "
           "are wall time per frame (draw to glFinish, median of " +
           fmt::format("{}", bench.timedFrames) + "), compared with `pom@64` of the same run; " +
           load + ".\n\nCommand: `" + commandLine(o) + "`\n\n" + table + "\n" + goals +
           "\nImage grid (`" + kGridImage + "`, " +
           (bench.gridMap.empty() ? bench.maps.back().name : bench.gridMap) +
           ", checker albedo): columns " + views + "; rows " + rows +
           ".\n\n![inverse displacement grid](images/inverse_displacement_gpu_grid.png)\n";
}

int run(const Options& o, const GlobalOptions& global) {
    auto bench = benchOptions(o);
    if (!bench) return reportError(bench.error());
    if (!o.docs.empty() && !std::filesystem::is_directory(o.docs + "/docs"))
        return reportError(outputError(o.docs + "/docs", "no docs directory to write into"));
    if (!global.quiet)
        bench->onCase = [](const std::string& map, const std::string& view) {
            std::fprintf(stderr, "  %s %s done\n", map.c_str(), view.c_str());
        };
    const std::string loadBefore = loadAverage();
    auto report = render::runInverseDisplacementBench(*bench);
    if (!report) return reportError(report.error());
    const TextTable table = render::inverseDisplacementTable(*report);
    const std::string goals = render::inverseDisplacementGoals(*report);
    std::fputs(table.aligned().c_str(), stdout);
    std::fputs(goals.c_str(), stdout);
    if (o.docs.empty()) return 0;

    const std::string gridPath = o.docs + "/" + kGridImage;
    std::filesystem::create_directories(std::filesystem::path(gridPath).parent_path());
    ImageWriteOptions png;
    png.space = ColorSpace::kSrgb;
    if (Status s = writeImage(gridPath, report->grid, png); !s) return reportError(s.error());
    const std::string load = fmt::format("load average {} before the run, {} after it (`uptime`)",
                                         loadBefore, loadAverage());
    const std::string section = docsSection(o, *bench, *report, table.markdown(), goals, load);
    if (Status s = replaceMarkdownSectionInFile(o.docs + "/docs/PERFORMANCE.md",
                                                "## Inverse displacement", section);
        !s)
        return reportError(s.error());
    return 0;
}

} // namespace

RunCommand addBenchInverseDisplacementSuite(CLI::App& parent, const GlobalOptions& global) {
    auto options = std::make_shared<Options>();
    CLI::App* sub = parent.add_subcommand(
        "inverse-displacement",
        "every displacement technique and step budget against ground-truth geometry: texel, "
        "depth, colour and silhouette errors, texture fetches and ms per frame");
    sub->add_option("--size", options->size, "frame width and height, pixels")
        ->capture_default_str();
    sub->add_option("--map-size", options->mapSize, "size of the procedural height maps, texels")
        ->capture_default_str();
    sub->add_option("--frames", options->frames, "timed frames per case (the median is kept)")
        ->capture_default_str();
    sub->add_option("--docs", options->docs,
                    "repository root: write the table into DIR/docs/PERFORMANCE.md and the grid "
                    "into DIR/docs/images/");
    sub->add_option("--technique", options->techniques,
                    "techniques, comma-separated: parallax, steep, pom, relief, maxmip, "
                    "tessellation, shell")
        ->delimiter(',')
        ->capture_default_str();
    sub->add_option(
           "--map", options->maps,
           "procedural height maps, comma-separated: bumps, step, spikes, bricks "
           "(default, without --map and --height: all four and data/sample/bricks_height.png, "
           "looked up under the --docs directory or else the working directory)")
        ->delimiter(',');
    sub->add_option("--height", options->heights,
                    "height map files to measure (alongside --map's maps, if given)");
    sub->add_option("--view", options->views,
                    "views, comma-separated: frontal, oblique, grazing, silhouette")
        ->delimiter(',')
        ->capture_default_str();
    sub->add_option("--steps", options->steps,
                    "max-step budgets of steep, pom and relief, comma-separated")
        ->delimiter(',')
        ->capture_default_str();
    return [options, &global]() { return run(*options, global); };
}

} // namespace meso::cli
