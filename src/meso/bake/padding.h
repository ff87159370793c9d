// Padding (edge dilation) of baked maps: texels outside every island take values from the
// nearest island, ring by ring, so that bilinear filtering and mip levels near a seam average
// island values instead of the background.
#pragma once

#include <meso/core/image.h>

#include <cstdint>
#include <span>

namespace meso {

// Padding width that fills the whole empty space.
inline constexpr int kPadFull = -1;

// How a padded texel combines its filled neighbours.
enum class PadBlend {
    kMean,        // their mean
    kUnitVectors, // their mean, first three channels renormalized as encoded unit vectors
    kFirst,       // a copy of the first in row order (id maps: values never blend)
};

// Fills up to `rings` texels (kPadFull: all) around the texels where `filled` is non-zero.
// Ring k (k = 1, 2, ...) holds the empty texels with an 8-neighbour in ring k-1 (ring 0: the
// islands); each combines those neighbours as `blend` says. Texels in the islands never
// change; `filled` is updated to mark what was filled. Deterministic (the result does not
// depend on thread count).
void padImage(Image& image, std::span<uint8_t> filled, int rings, PadBlend blend);

} // namespace meso
