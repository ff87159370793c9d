// meso height2normal IN -o OUT: tangent-space normal map (or derivative map) from a height map
// (the job is jobs/height_to_normal_job.h).
#include "command.h"
#include "job_options.h"

#include <meso/jobs/height_to_normal_job.h>
#include <meso/jobs/job_registry.h>

namespace meso::cli {

RunCommand addHeight2NormalCommand(CLI::App& parent, const GlobalOptions&) {
    CLI::App* sub = parent.add_subcommand("height2normal", jobSummary("height2normal"));
    return addJobCommand(*sub, heightToNormalJobFields(), runHeightToNormalJob);
}

} // namespace meso::cli
