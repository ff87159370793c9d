// meso tangents IN -o OUT.gltf|.glb [--method mikktspace|lengyel] [--uv-set N]: the mesh with
// per-vertex TANGENT written as glTF 2.0 (the job is jobs/tangents_job.h).
#include "command.h"
#include "job_options.h"

#include <meso/jobs/tangents_job.h>
#include <meso/jobs/job_registry.h>

namespace meso::cli {

RunCommand addTangentsCommand(CLI::App& parent, const GlobalOptions&) {
    CLI::App* sub = parent.add_subcommand("tangents", jobSummary("tangents"));
    return addJobCommand(*sub, tangentsJobFields(), runTangentsJob);
}

} // namespace meso::cli
