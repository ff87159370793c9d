// Mip-level geometry and the area-weighted box filter every linear normal-map statistic goes
// through (mean normal, slope moments, Toksvig lengths). Level sizes follow OpenGL and OpenEXR's
// ROUND_DOWN mode, so the chains meso writes are the ones GPUs and OpenEXR expect.
//
// Non-power-of-two sizes: a level texel x' of a level W' wide covers the interval
// [x' W / W', (x' + 1) W / W') of the level above (W wide), which is not a whole number of
// texels when W is odd. Each source texel is weighted by the length of its overlap with that
// interval (divided by W / W'), separably in x and y. The weights of a destination texel sum to
// 1 and the weights a source texel hands out sum to W' / W, so the mean of every level equals
// the mean of level 0 exactly: nothing is dropped or counted twice.
#pragma once

#include <meso/core/image.h>

#include <span>
#include <vector>

namespace meso {

// Width and height of level `level` of a chain whose level 0 is width × height:
// max(1, floor(size / 2^level)) per axis (OpenGL, OpenEXR ROUND_DOWN).
struct LevelSize {
    int width = 0;
    int height = 0;
};
LevelSize mipLevelSize(int width, int height, int level);

// Number of levels down to 1 × 1: floor(log2(max(width, height))) + 1.
int mipLevelCount(int width, int height);

// One source texel's share in a destination texel along one axis.
struct AxisTap {
    int source = 0;
    float weight = 0; // overlap length / (source size / destination size); taps sum to 1
};

// For each of `destinationSize` texels, the source texels (of `sourceSize`) it covers with
// their area weights, in increasing source order. destinationSize must be in [1, sourceSize].
std::vector<std::vector<AxisTap>> areaTaps(int sourceSize, int destinationSize);

// Area-weighted downsampling of interleaved float planes (any channel count, not only the 1-4
// of Image): `source` holds width × height × channels values, the result holds
// destinationWidth × destinationHeight × channels. Rows are computed in parallel with a fixed
// grain, so the result is the same at any thread count.
std::vector<float> downsampleArea(std::span<const float> source, int width, int height,
                                  int channels, int destinationWidth, int destinationHeight);

// The next level of `image` (size mipLevelSize(w, h, 1)), by downsampleArea.
Image downsampleToNextLevel(const Image& image);

} // namespace meso
