// meso mips as a library call: the full mip chain of a texture file, written as one file holding
// every level (.exr, .tif, .dds, .ktx2) or one file per level (<stem>_mip<L>). Tangent-space
// normal maps (content "normal") keep each texel's distribution of normals
// (filter/normal_mips.h), with an optional roughness chain; colour maps are filtered in linear
// light and data maps as stored (filter/color_mips.h), cut-outs keeping their alpha coverage.
#pragma once

#include <meso/core/job_fields.h>
#include <meso/core/result.h>
#include <meso/filter/color_mips.h>
#include <meso/filter/normal_mips.h>
#include <meso/jobs/job.h>
#include <meso/jobs/option_kinds.h>
#include <meso/maps/block_compression.h>

#include <optional>

#include <string>

namespace meso {

struct MipsJob {
    std::string input, output;
    MipMethod method = MipMethod::kBox;
    int lobes = 1;                     // vmf lobes per texel (1..4), fitted by EM when > 1
    int iterations = 12;               // EM steps per texel (1..200)
    std::string roughness;             // also write a perceptual-roughness chain here
    double baseRoughness = 0;          // the material's perceptual roughness at level 0
    int bits = 0;                      // 8, 16, 32; 0: by format
    std::optional<BlockFormat> format; // of a .dds / .ktx2 chain; none: by method and content
    Bc7Quality bc7Quality = Bc7Quality::kDefault;
    MipContent content = MipContent::kNormal; // color: sRGB, filtered in linear light
    MipFilter filter = MipFilter::kBox;       // of color and data chains
    EdgeMode wrap = EdgeMode::kClamp;         // of color and data chains; repeat: tiling
    float alphaCutoff = -1;                   // color and data: keep alpha coverage at it; < 0: off
    int zstd = 0;                             // .ktx2 chains: zstd supercompression level, 0 none
};

JobFields<MipsJob> mipsJobFields();

// The report lists the levels and every file written.
Result<JobResult> runMipsJob(const MipsJob& job, const JobHooks& hooks = {});

} // namespace meso
