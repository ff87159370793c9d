#include <meso/jobs/tangents_job.h>

#include <meso/jobs/option_names.h>
#include <meso/core/atomic_file.h>
#include <meso/core/progress.h>
#include <meso/io/mesh/gltf_writer.h>
#include <meso/io/mesh/mesh_io.h>
#include <meso/tangent/tangent_space.h>

#include <fmt/format.h>

namespace meso {

namespace {

const JobField<TangentsJob> kFields[] = {
    {"input", &TangentsJob::input, "mesh (.obj .ply .fbx .gltf .glb .stl)", true, true},
    {"output", &TangentsJob::output, "output .gltf or .glb", true, false, "-o"},
    {"method", choiceField(&TangentsJob::method, tangentMethodNames()),
     "mikktspace: the industry's contract (glTF, bakers); lengyel: the per-triangle solve "
     "averaged per vertex and Gram-Schmidt orthogonalized, with a fallback frame for meshes "
     "without UVs"},
    {"uv-set", &TangentsJob::uvSet, "UV set the tangents follow (becomes TEXCOORD_0)"},
};

} // namespace

JobFields<TangentsJob> tangentsJobFields() { return kFields; }

Result<JobResult> runTangentsJob(const TangentsJob& job, const JobHooks& hooks) {
    if (job.input.empty() || job.output.empty())
        return usageError("tangents needs an input and --output");
    if (job.uvSet < 0) return usageError("--uv-set must not be negative");
    const std::string inputs[] = {job.input};
    const std::string outputs[] = {job.output};
    if (Status s = checkOutputs(outputs, inputs); !s) return s.error();
    const TangentMethod method = job.method;

    Progress progress("tangents", 3, "steps");
    Result<Mesh> mesh = readMesh(job.input);
    if (!mesh) return mesh.error();
    progress.advance(1);
    if (!mesh->hasUvs() && method == TangentMethod::kLengyel)
        hooks.warn("'" + job.input +
                   "' has no UVs: using the fallback frame (tangents that follow no texture; "
                   "fine for lighting, wrong for normal maps)");
    Result<Mesh> out = withTangents(*mesh, method, job.uvSet, job.input);
    if (!out) return out.error();
    progress.advance(1);
    GltfWriteOptions write;
    write.uvSet = job.uvSet;
    if (Status s = writeGltf(job.output, *out, write); !s) return s.error();
    progress.advance(1);
    progress.finish();
    return JobResult{{job.output},
                     fmt::format("{}: {} triangles, {} vertices ({} in '{}'), tangents by {}",
                                 job.output, out->triangleCount(), out->vertexCount(),
                                 mesh->vertexCount(), job.input, toString(method))};
}

} // namespace meso
