// Dither thresholds for quantizing maps to 8 bits: instead of rounding (code = floor(v + 1/2)),
// a dithered quantizer uses code = floor(v + t(x, y)) with a threshold t in (0, 1) that varies
// over the image, so that the mean of the codes over a neighbourhood tracks the unquantized value
// and banding in smooth gradients becomes fine noise.
//
// Ordered dithering uses the 8×8 Bayer matrix (Bayer, "An optimum method for two-level
// rendition of continuous-tone pictures", ICC 1973). Blue-noise dithering uses a 64×64 mask made
// by Ulichney's void-and-cluster method ("The void-and-cluster method for dither array
// generation", SPIE 1913, 1993), generated in code, deterministically, on first use.
#pragma once

#include <meso/core/image.h>

#include <cstdint>
#include <span>
#include <string_view>
#include <optional>

namespace meso {

enum class Dither {
    kNone,      // round to nearest (t = 1/2 everywhere)
    kOrdered,   // 8×8 Bayer matrix
    kBlueNoise, // 64×64 void-and-cluster mask
};

// The threshold t in (0, 1) at texel (x, y) for channel c. The pattern tiles the image; each
// channel reads the mask at a different offset so the channels' errors are uncorrelated.
// Thread-safe (the blue-noise mask is built once, under a static initializer).
float ditherThreshold(Dither dither, int x, int y, int channel);

// The 64×64 blue-noise mask: a permutation of 0 .. 4095 (rank of each texel), row-major.
std::span<const uint16_t> blueNoiseRanks();
inline constexpr int kBlueNoiseSize = 64;

// `image` with every value replaced by code / 255, code = clamp(floor(v · 255 + t), 0, 255) with
// t = ditherThreshold(dither, x, y, channel): writing the result as 8 bits stores exactly those
// codes. For any map in [0, 1] (the baker's normal, height and AO maps); it works in place
// (pass the image by std::move), in parallel over rows.
Image ditheredTo8Bit(Image image, Dither dither);

std::optional<Dither> parseDither(std::string_view name);
const char* toString(Dither dither);

} // namespace meso
