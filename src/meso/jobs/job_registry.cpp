#include <meso/jobs/job_registry.h>

#include <meso/core/job_fields.h>
#include <meso/jobs/bake_job.h>
#include <meso/jobs/convert_job.h>
#include <meso/jobs/height_to_normal_job.h>
#include <meso/jobs/mips_job.h>
#include <meso/jobs/normal_to_height_job.h>
#include <meso/jobs/tangents_job.h>

#include <type_traits>

namespace meso {

namespace {

// Path fields that name files a job writes; every other path field is read.
bool isOutputKey(const std::string& key) {
    return key == "output" || key == "roughness" || key == "gltf";
}

template <class Job>
std::vector<std::string> jobInputs(const Job& job, JobFields<Job> fields) {
    std::vector<std::string> inputs;
    for (const JobField<Job>& f : fields) {
        if (!f.isPath || isOutputKey(f.key)) continue;
        if (const auto* one = std::get_if<std::string Job::*>(&f.member)) {
            if (!(job.**one).empty()) inputs.push_back(job.**one);
        } else if (const auto* list = std::get_if<std::vector<std::string> Job::*>(&f.member)) {
            for (const std::string& s : job.**list) inputs.push_back(s);
        }
    }
    return inputs;
}

// A job with nothing to check beyond what its typed fields hold.
template <class Job>
Status noChecks(const Job&, const std::string&) {
    return {};
}

// The registry's row of one typed job.
template <class Job>
JobKind kindOf(const char* name, const char* summary, JobFields<Job> (*fields)(),
               Status (*validate)(const Job&, const std::string&),
               Result<JobResult> (*run)(const Job&, const JobHooks&)) {
    JobKind kind{name, summary, {}, {}};
    for (const JobField<Job>& f : fields()) kind.fields.emplace_back(f.key, f.help);
    kind.prepare = [name, fields, validate, run](const nlohmann::json& json,
                                                 const std::string& source,
                                                 const std::string& baseDir) -> Result<BatchJob> {
        Job job;
        const std::string ignored[] = {"command"};
        if (Status s = applyJobJson(job, json, fields(), source, baseDir, ignored); !s)
            return s.error();
        if (job.output.empty()) return usageError(source, "the job has no \"output\"");
        if (Status s = validate(job, source); !s) return s.error();
        BatchJob batch;
        batch.command = name;
        batch.options = jobToJson(job, fields());
        batch.inputs = jobInputs(job, fields());
        batch.output = job.output;
        batch.run = [job, run](const JobHooks& hooks) { return run(job, hooks); };
        return batch;
    };
    return kind;
}

// The bake's own result, as every job's: its files, and what it measured for the sidecar.
Result<JobResult> runBakeAsJob(const BakeJob& job, const JobHooks& hooks) {
    RunBakeOptions options;
    options.warning = hooks.warning;
    Result<BakeJobResult> baked = runBakeJob(job, options);
    if (!baked) return baked.error();
    nlohmann::json details = {{"reach", baked->summary["reach"]},
                              {"ray_directions", baked->summary["ray_directions"]}};
    if (baked->summary.contains("miss_report"))
        details["miss_report"] = baked->summary["miss_report"];
    return JobResult{baked->outputs, {}, details};
}

const std::vector<JobKind>& registry() {
    static const std::vector<JobKind> kinds = {
        kindOf<TangentsJob>("tangents",
                            "add per-vertex tangents (MikkTSpace or Lengyel's construction), "
                            "write glTF",
                            tangentsJobFields, noChecks<TangentsJob>, runTangentsJob),
        kindOf<HeightToNormalJob>(
            "height2normal", "tangent-space normal map (or derivative map) from a height map",
            heightToNormalJobFields, noChecks<HeightToNormalJob>, runHeightToNormalJob),
        kindOf<NormalToHeightJob>(
            "normal2height", "integrate a tangent-space normal map to a height map",
            normalToHeightJobFields, noChecks<NormalToHeightJob>, runNormalToHeightJob),
        kindOf<ConvertJob>("convert", "change a normal map's encoding, green convention or space",
                           convertJobFields, noChecks<ConvertJob>, runConvertJob),
        kindOf<BakeJob>("bake",
                        "bake normal, height, AO, curvature, thickness, id, colour and material "
                        "maps of a high mesh into a low mesh's UVs, or an engine's whole material",
                        bakeJobFields, validateBakeJob, runBakeAsJob),
        kindOf<MipsJob>("mips",
                        "mip chain of a normal map that keeps each texel's distribution of "
                        "normals; colour, data and cut-out chains",
                        mipsJobFields, noChecks<MipsJob>, runMipsJob),
    };
    return kinds;
}

} // namespace

std::span<const JobKind> jobRegistry() { return registry(); }

const JobKind* findJobKind(std::string_view name) {
    for (const JobKind& kind : registry())
        if (name == kind.name) return &kind;
    return nullptr;
}

const char* jobSummary(std::string_view name) {
    const JobKind* kind = findJobKind(name);
    return kind ? kind->summary : "";
}

} // namespace meso
