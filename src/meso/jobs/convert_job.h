// meso convert as a library call: a normal map file re-encoded, its green convention changed,
// or moved between object and tangent space for a mesh's MikkTSpace frames.
#pragma once

#include <meso/core/job_fields.h>
#include <meso/core/result.h>
#include <meso/jobs/job.h>

#include <string>

namespace meso {

struct ConvertJob {
    std::string input, output;
    std::string encoding = "same";      // output encoding; same: the input's
    std::string inputEncoding = "auto"; // auto: meso:encoding metadata, else channels and depth
    std::string y = "same";             // output green convention: same, gl, dx
    std::string inputY = "auto";        // auto: meso:green metadata, else guessed
    std::string dither = "none";
    std::string space; // "", "object" or "tangent" (needs mesh)
    std::string mesh;
    std::string format = "auto";        // block format of a .dds / .ktx2 output
    std::string bc7Quality = "default"; // bc7 search effort: fast, default, slow
    std::string astcNormal = "xxxy";    // ASTC normal-map layout: xxxy (x in RGB, y in A) or rg
    int zstd = 0;                       // .ktx2 output: zstd supercompression level, 0 none
    // What the map is, for outputs that hold both kinds (bc4, bc7, ASTC): "auto" (a normal map
    // where its content looks like one), "normal", or "texture" (its texels stored as they are).
    std::string content = "auto";
    bool force = false; // convert maps that do not look like the expected space
};

JobFields<ConvertJob> convertJobFields();

Result<JobResult> runConvertJob(const ConvertJob& job, const JobHooks& hooks = {});

} // namespace meso
