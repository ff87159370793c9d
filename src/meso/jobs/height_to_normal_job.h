// meso height2normal as a library call: a tangent-space normal map (or a derivative map) from a
// height map file (maps/height_to_normal.h does the work on images).
#pragma once

#include <meso/core/job_fields.h>
#include <meso/core/result.h>
#include <meso/jobs/job.h>
#include <meso/maps/block_compression.h>
#include <meso/maps/dither.h>
#include <meso/maps/encoding.h>
#include <meso/maps/height_to_normal.h>
#include <meso/maps/normal_map_detect.h>

#include <optional>

#include <string>

namespace meso {

struct HeightToNormalJob {
    std::string input, output;
    DerivativeFilter filter = DerivativeFilter::kCentral;
    EdgeWrap wrap = EdgeWrap::kRepeat;
    GreenConvention y = GreenConvention::kOpenGl; // written
    Encoding encoding = Encoding::kRgb8;
    Dither dither = Dither::kNone;
    std::optional<BlockFormat> format;    // of a .dds / .ktx2 output; none: bc5
    double heightScale = 4.0;             // texels of height per value 1
    double heightMesh = 0, texelSize = 0; // mesh units; both > 0 replace heightScale
    bool derivative = false;              // a float derivative map instead
    bool strict = false;                  // refuse colour images
};

JobFields<HeightToNormalJob> heightToNormalJobFields();

// Errors: usage (bad values), input (unreadable, a colour image with strict), output.
Result<JobResult> runHeightToNormalJob(const HeightToNormalJob& job, const JobHooks& hooks = {});

} // namespace meso
