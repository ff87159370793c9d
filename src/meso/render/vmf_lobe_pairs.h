// The GPU layout of a vmf chain (src/meso/filter/normal_mips.h) for
// shaders/normal_filtering/vmf.frag: each texel's four lobes in two RGBA32UI textures, two lobes
// per texel, 64 bits a lobe:
//   x / z  packUnorm2x16 of the octahedral square point of μ (maps/octahedral.h), mapped to [0, 1]
//   y / w  packHalf2x16(1 − r, α)
// The shader reads two lobes per fetch instead of one (half the fetches of four RGBA32F
// textures, which dominate its cost) and gets 1 − r without the cancellation of 1 − |rμ|, so κ
// near 1e5 keeps its precision in 16 bits.
// Packing also compacts each texel: lobes whose directions lie within `mergeAngle` radians of a
// heavier one are merged into it by their moments (α r μ and α add), which keeps the texel's
// mean normal and widens the lobe by the spread it absorbs; the survivors are sorted by weight
// and empty ones get α = 0, so the shader skips pair 1 wherever lobe 1 is empty.
#pragma once

#include <meso/filter/normal_mips.h>

#include <array>
#include <cstdint>
#include <vector>

namespace meso::render {

// 2°: about half the angular width (1/√s) of a Blinn-Phong highlight of exponent 256, the
// glossiest material of the normal-filtering bench. On its two wave maps the merge leaves the
// RMSE against supersampling unchanged to three digits in every texels-per-pixel bin, and it
// leaves at most two lobes (no second fetch) in 78% and 39% of level 1's texels, where EM had
// found four; coarser levels keep theirs. 5° already costs 3–5% (docs/ALGORITHMS.md, "vmf at
// real-time cost"). Sharper highlights see merged lobes as slightly wider ones.
inline constexpr float kDefaultLobeMergeAngle = 0.0349f;

struct VmfLobePairLevel {
    int width = 0, height = 0;
    std::array<std::vector<uint32_t>, 2> texels; // RGBA32UI, rows as the chain's levels
};

// Every level of `chain` (a vmf chain of 1 to 4 lobes), packed. Deterministic; runs in parallel.
std::vector<VmfLobePairLevel> packVmfLobePairs(const NormalMipChain& chain,
                                               float mergeAngle = kDefaultLobeMergeAngle);

// The lobes of one packed texel, decoded as the shader decodes them (for tests): weight, unit
// direction and mean length, four entries, empty ones with weight 0.
std::vector<VmfLobe> unpackVmfLobePair(const VmfLobePairLevel& level, int x, int y);

// Merges the lobes within `mergeAngle` of a heavier one and sorts them by decreasing weight.
std::vector<VmfLobe> compactVmfLobes(std::vector<VmfLobe> lobes, float mergeAngle);

} // namespace meso::render
