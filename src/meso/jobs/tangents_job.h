// meso tangents as a library call: a mesh file with per-vertex tangents (MikkTSpace, or
// Lengyel's per-triangle construction) written as glTF 2.0.
#pragma once

#include <meso/core/job_fields.h>
#include <meso/core/result.h>
#include <meso/jobs/job.h>
#include <meso/tangent/tangent_space.h>

#include <string>

namespace meso {

struct TangentsJob {
    std::string input, output;
    TangentMethod method = TangentMethod::kMikkTSpace;
    int uvSet = 0;
};

JobFields<TangentsJob> tangentsJobFields();

// The report names the counts and the method.
Result<JobResult> runTangentsJob(const TangentsJob& job, const JobHooks& hooks = {});

} // namespace meso
