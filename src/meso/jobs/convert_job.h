// meso convert as a library call: a normal map file re-encoded, its green convention changed,
// or moved between object and tangent space for a mesh's MikkTSpace frames.
#pragma once

#include <meso/core/job_fields.h>
#include <meso/core/result.h>
#include <meso/jobs/job.h>
#include <meso/jobs/option_kinds.h>
#include <meso/maps/block_compression.h>
#include <meso/maps/dither.h>
#include <meso/maps/encoding.h>
#include <meso/maps/normal_map_detect.h>

#include <optional>

#include <string>

namespace meso {

struct ConvertJob {
    std::string input, output;
    std::optional<Encoding> encoding;      // of the output; none: the input's
    std::optional<Encoding> inputEncoding; // none: meso:encoding metadata, else channels, depth
    std::optional<GreenConvention> y;      // of the output; none: the input's
    std::optional<GreenConvention> inputY; // none: meso:green metadata, else guessed
    Dither dither = Dither::kNone;
    std::optional<MapSpace> space; // the output's, from the other space (needs mesh); none: kept
    std::string mesh;
    std::optional<BlockFormat> format; // of a .dds / .ktx2 output; none: by the map's space
    Bc7Quality bc7Quality = Bc7Quality::kDefault;
    AstcNormalLayout astcNormal = AstcNormalLayout::kXxxy;
    int zstd = 0; // .ktx2 output: zstd supercompression level, 0 none
    // What the map is, for outputs that hold both kinds (bc4, bc7, ASTC): auto (a normal map
    // where its content looks like one), normal, or texture (its texels stored as they are).
    ConvertContent content = ConvertContent::kAuto;
    bool force = false; // convert maps that do not look like the expected space
};

JobFields<ConvertJob> convertJobFields();

Result<JobResult> runConvertJob(const ConvertJob& job, const JobHooks& hooks = {});

} // namespace meso
