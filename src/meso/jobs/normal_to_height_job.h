// meso normal2height as a library call: a tangent-space normal map file integrated back to a
// height map file (maps/normal_to_height.h does the work on images).
#pragma once

#include <meso/core/job_fields.h>
#include <meso/core/result.h>
#include <meso/jobs/job.h>
#include <meso/maps/encoding.h>
#include <meso/maps/normal_map_detect.h>
#include <meso/maps/normal_to_height.h>

#include <optional>

#include <string>

namespace meso {

struct NormalToHeightJob {
    std::string input, output;
    Integration method = Integration::kFourier; // fourier (tileable) or poisson
    std::optional<GreenConvention> y;           // of the input; none: metadata, else guessed
    std::optional<Encoding> encoding;           // of the input; none: by metadata and depth
    double heightScale = 0; // texels per output value 1; 0: fit the range to [0, 1]
    bool force = false;     // integrate maps that do not look tangent-space
};

JobFields<NormalToHeightJob> normalToHeightJobFields();

// The report names the height range and the integrability residual.
Result<JobResult> runNormalToHeightJob(const NormalToHeightJob& job, const JobHooks& hooks = {});

} // namespace meso
