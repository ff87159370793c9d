// meso mips IN -o OUT [--method box|toksvig|lean|vmf] [--lobes K] [--roughness OUT_R]: a full
// mip chain of a tangent-space normal map that keeps the distribution of normals each texel
// covers (the job is jobs/mips_job.h).
#include "command.h"
#include "job_options.h"

#include <meso/jobs/mips_job.h>
#include <meso/jobs/job_registry.h>

namespace meso::cli {

RunCommand addMipsCommand(CLI::App& parent, const GlobalOptions&) {
    CLI::App* sub = parent.add_subcommand("mips", jobSummary("mips"));
    return addJobCommand(*sub, mipsJobFields(), runMipsJob);
}

} // namespace meso::cli
