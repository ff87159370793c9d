// 8-bit output with ordered dithering, for the baker's maps: quantizing a smooth normal or
// height map to 255 levels without dithering leaves visible bands; a threshold matrix turns the
// rounding error into fine, fixed noise of at most one code.
#pragma once

#include <meso/core/image.h>

namespace meso {

// Returns `image` with every value replaced by code / 255, where code = floor(value · 255 +
// threshold(x, y)) clamped to [0, 255] and threshold is the 8×8 Bayer matrix's (i + 0.5) / 64
// (Bayer, "An optimum method for two-level rendition of continuous-tone pictures", 1973). Every
// channel of a pixel uses the same threshold. Writing the result as 8 bits reproduces the codes
// exactly. (A local encoder until maps/encoding.h provides the shared one.)
Image ditherTo8Bit(const Image& image);
// The same, in place: no second copy of a map that can be hundreds of megabytes.
void ditherTo8BitInPlace(Image& image);

} // namespace meso
