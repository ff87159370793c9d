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

// Fills up to `rings` texels (kPadFull: all) around the texels where `filled` is non-zero.
// Ring k (k = 1, 2, ...) holds the empty texels with an 8-neighbour in ring k-1 (ring 0: the
// islands); each takes the mean of those neighbours. With `unitVectors`, the first three
// channels are encoded unit vectors (0.5·n + 0.5): the mean is renormalized. Texels in the
// islands never change; `filled` is updated to mark what was filled. Deterministic (the result
// does not depend on thread count).
void padImage(Image& image, std::span<uint8_t> filled, int rings, bool unitVectors);

} // namespace meso
