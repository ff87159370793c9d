// meso normal2height as a library call: a tangent-space normal map file integrated back to a
// height map file (maps/normal_to_height.h does the work on images).
#pragma once

#include <meso/core/job_fields.h>
#include <meso/core/result.h>
#include <meso/jobs/job.h>

#include <string>

namespace meso {

struct NormalToHeightJob {
    std::string input, output;
    std::string method = "fourier"; // fourier (tileable) or poisson
    std::string y = "auto";         // green convention of the input: auto, gl, dx
    std::string encoding = "auto";  // encoding of the input
    double heightScale = 0;         // texels per output value 1; 0: fit the range to [0, 1]
    bool force = false;             // integrate maps that do not look tangent-space
};

JobFields<NormalToHeightJob> normalToHeightJobFields();

// The report names the height range and the integrability residual.
Result<JobResult> runNormalToHeightJob(const NormalToHeightJob& job, const JobHooks& hooks = {});

} // namespace meso
