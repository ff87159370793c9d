// meso bake: the maps of a high mesh (normals, heights, AO and bent normals, thickness,
// curvature, positions, ids, colours) in a low mesh's UV atlas. Option parsing and the summary's
// printing only; the bake is runBakeJob (src/meso/jobs/bake_job.h), which the batch runner and the
// Python module call as well.
#include "command.h"
#include "job_options.h"

#include <meso/jobs/bake_job.h>
#include <meso/jobs/job_registry.h>

#include <cstdio>
#include <memory>

namespace meso::cli {

namespace {

void printSummary(const nlohmann::json& j, bool json) {
    if (json) {
        std::printf("%s\n", j.dump().c_str());
        return;
    }
    const auto count = [&j](const char* key) { return j[key].get<unsigned long long>(); };
    const unsigned long long rays = count("rays"), misses = count("misses");
    std::printf("baked %llu texels, %llu rays: %llu hits, %llu misses (%.2f%%)\n", count("texels"),
                rays, count("hits"), misses, rays ? 100.0 * double(misses) / double(rays) : 0.0);
    if (j.contains("udim_tiles")) {
        const nlohmann::json& tiles = j["udim_tiles"];
        std::printf("%zu UDIM tiles, %d to %d\n", tiles.size(), tiles.front().get<int>(),
                    tiles.back().get<int>());
    }
    if (j.contains("reach"))
        for (const nlohmann::json& r : j["reach"]) {
            const std::string group =
                r.contains("group") ? " (group '" + r["group"].get<std::string>() + "')" : "";
            const float front = r["front"], back = r["back"];
            if (front < 0 && back < 0) continue; // the cage's own
            std::printf("reach%s: %g outside, %g inside the low surface, mesh units along its "
                        "normal (%s); rays %s\n",
                        group.c_str(), front, back,
                        r["measured"].get<bool>() ? "measured from the meshes" : "as given",
                        j["ray_directions"].get<std::string>().c_str());
        }
    const float lo = j["height_range"][0], hi = j["height_range"][1];
    if (hi > lo) std::printf("height range %g .. %g mesh units\n", lo, hi);
    const nlohmann::json& s = j["seconds"];
    std::printf("seconds: load %.3f, bvh %.3f, rays %.3f, pad %.3f, write %.3f (%.2f Mrays/s)\n",
                s["load"].get<double>(), s["bvh"].get<double>(), s["rays"].get<double>(),
                s["pad"].get<double>(), s["write"].get<double>(),
                j["rays_per_second"].get<double>() * 1e-6);
    const nlohmann::json& m = j["memory"];
    std::printf("memory: peak %s (estimated beforehand: %s)\n",
                formatByteSize(m["peak_bytes"].get<uint64_t>()).c_str(),
                formatByteSize(m["estimated_bytes"].get<uint64_t>()).c_str());
}

} // namespace

RunCommand addBakeCommand(CLI::App& parent, const GlobalOptions&) {
    CLI::App* sub = parent.add_subcommand("bake", jobSummary("bake"));
    auto options = std::make_shared<JobOptions<BakeJob>>(*sub, bakeJobFields());
    auto json = std::make_shared<bool>(false);
    sub->add_flag("--json", *json, "print a one-line JSON summary");
    auto listMaps = std::make_shared<bool>(false);
    sub->add_flag("--list-maps", *listMaps,
                  "print the maps and the engine presets as Markdown tables, and exit");
    return [options, json, listMaps] {
        if (*listMaps) {
            std::printf("%s\n%s", bakeMapsMarkdown().c_str(), enginePresetsMarkdown().c_str());
            return 0;
        }
        Result<BakeJob> job = options->job();
        if (!job) return reportError(job.error());
        RunBakeOptions run;
        run.warning = warn;
        run.summary = [json](const nlohmann::json& j) { printSummary(j, *json); };
        Result<BakeJobResult> result = runBakeJob(*job, run);
        if (!result) return reportError(result.error());
        // A reach measured for the whole bake goes into the saved job, so that it replays with
        // the distances this run chose (bake groups' are measured again: the same numbers).
        if (!options->saveFile().empty() && result->reach.size() == 1 &&
            result->reach[0].measured && result->reach[0].group.empty()) {
            BakeJob saved = *job;
            saved.maxFront = result->reach[0].frontMeshUnits;
            saved.maxBack = result->reach[0].backMeshUnits;
            if (Status s = writeJobFile(saved, options->saveFile(), bakeJobFields()); !s)
                return reportError(s.error());
        }
        return 0;
    };
}

} // namespace meso::cli
