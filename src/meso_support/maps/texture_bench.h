// What the block-compression benchmarks (bench/block_compression.cpp, bc1_bc3.cpp, astc.cpp)
// share besides the command timing of core/command_timing.h: their test height map, PSNR, and
// reading a result or stopping.
#pragma once

#include <meso/core/image.h>

#include <string>

namespace meso {

// Heights of a real-looking surface, `size`² texels: the bricks sample of data/ (the source tree
// at `sourceDir`) tiled 4×4 plus a fine sin·sin grain of amplitude 0.02.
Image bricksWithGrain(const std::string& sourceDir, int size);

// PSNR in dB of channels [first, first + count) of `b` against `a` (values in [0, 1], the same
// size; each with its own channel count); the error floor is 1e-20.
double psnr(const Image& a, const Image& b, int first, int count);

// The image of `path` (level 0 of a block file, decoded), or the error on stderr and exit 1.
Image readImageOrExit(const std::string& path);

} // namespace meso
