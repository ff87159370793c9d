// meso convert IN -o OUT: change a normal map's encoding, green convention, or space (the job
// is jobs/convert_job.h).
#include "command.h"
#include "job_options.h"

#include <meso/jobs/convert_job.h>
#include <meso/jobs/job_registry.h>

namespace meso::cli {

RunCommand addConvertCommand(CLI::App& parent, const GlobalOptions&) {
    CLI::App* sub = parent.add_subcommand("convert", jobSummary("convert"));
    return addJobCommand(*sub, convertJobFields(), runConvertJob);
}

} // namespace meso::cli
