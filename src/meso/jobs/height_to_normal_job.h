// meso height2normal as a library call: a tangent-space normal map (or a derivative map) from a
// height map file (maps/height_to_normal.h does the work on images).
#pragma once

#include <meso/core/job_fields.h>
#include <meso/core/result.h>
#include <meso/jobs/job.h>

#include <string>

namespace meso {

struct HeightToNormalJob {
    std::string input, output;
    std::string filter = "central"; // central, sobel, scharr
    std::string wrap = "repeat";    // repeat, clamp
    std::string y = "gl";           // green convention written
    std::string encoding = "rgb8";
    std::string dither = "none";
    std::string format = "auto";          // block format of a .dds / .ktx2 output
    double heightScale = 4.0;             // texels of height per value 1
    double heightMesh = 0, texelSize = 0; // mesh units; both > 0 replace heightScale
    bool derivative = false;              // a float derivative map instead
    bool strict = false;                  // refuse colour images
};

JobFields<HeightToNormalJob> heightToNormalJobFields();

// Errors: usage (bad values), input (unreadable, a colour image with strict), output.
Result<JobResult> runHeightToNormalJob(const HeightToNormalJob& job, const JobHooks& hooks = {});

} // namespace meso
