// A synthetic bumpy material for judging normal-map filters: the analytic normals of a periodic
// height field of random plane waves, steeper across x than along it, so the distribution of
// normals a texel covers at coarse levels is anisotropic and multi-modal (hammered, brushed or
// corrugated metal). `meso bench normal-filtering` and bench/normal_filtering.cpp render it.
#pragma once

#include <meso/core/image.h>
#include <meso/filter/normal_mips.h>

#include <cstdint>

namespace meso {

struct WaveNormalOptions {
    int width = 1024;
    int height = 1024;
    int minCycles = 8;  // periods of the slowest wave across the map's shorter side
    int maxCycles = 80; // periods of the fastest
    uint32_t seed = 1;
    int waves = 20;
    double slope = 0.12; // slope amplitude of each wave
};

// The width × height tangent-space normals (+Z out, +Y green) of the height field
// h(x, y) = Σ a_k sin(k_x x + k_y y + φ_k), each wave periodic over the map (integer cycles), so
// the map tiles seamlessly. Deterministic for a seed. Every width and height ≥ 1.
DecodedNormals waveNormalMap(const WaveNormalOptions& options);

// The map as a linear RGB image, c = 0.5 + 0.5 n, as `meso render` reads normal maps.
Image encodeNormalMap(const DecodedNormals& normals);

} // namespace meso
