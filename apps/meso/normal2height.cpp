// meso normal2height IN -o OUT: integrate a tangent-space normal map back to a height map (the
// job is jobs/normal_to_height_job.h).
#include "command.h"
#include "job_options.h"

#include <meso/jobs/normal_to_height_job.h>
#include <meso/jobs/job_registry.h>

namespace meso::cli {

RunCommand addNormal2HeightCommand(CLI::App& parent, const GlobalOptions&) {
    CLI::App* sub = parent.add_subcommand("normal2height", jobSummary("normal2height"));
    return addJobCommand(*sub, normalToHeightJobFields(), runNormalToHeightJob);
}

} // namespace meso::cli
