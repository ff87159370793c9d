// The vector an rgb normal-map texel's codes c in [0, 1] stand for: n = 2c − 1, not yet
// renormalized; a two-channel texel rebuilds z = sqrt(max(0, 1 − x² − y²)). The one decode of
// raw codes that the map guess (maps/normal_map_detect) and the mip filters (filter/normal_mips)
// share; maps/encoding.h decodes the quantized codes of every encoding meso writes.
#pragma once

#include <meso/core/code_image.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace meso {

// `p` holds at least two samples (floats or 8-bit codes, sampleValue), three where
// channels >= 3.
template <class Sample>
glm::vec3 rgbCodeVector(const Sample* p, int channels) {
    const float x = 2 * sampleValue(p[0]) - 1, y = 2 * sampleValue(p[1]) - 1;
    const float z =
        channels >= 3 ? 2 * sampleValue(p[2]) - 1 : std::sqrt(std::max(0.0f, 1 - x * x - y * y));
    return {x, y, z};
}

} // namespace meso
