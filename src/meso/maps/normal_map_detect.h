// Tells what kind of map an image is: a tangent-space normal map (vectors near +Z), an
// object-space normal map (unit vectors in all directions), or not a normal map; and for
// tangent-space maps, which green-channel convention it follows.
#pragma once

#include <meso/core/image.h>

#include <string>

namespace meso {

enum class NormalMapKind { kNotNormalMap, kTangentSpace, kObjectSpace };
enum class GreenConvention { kUnknown, kOpenGl, kDirectX };

struct NormalMapGuess {
    NormalMapKind kind = NormalMapKind::kNotNormalMap;
    double unitShare = 0; // share of texels whose decoded vector has length 1 ± 0.1
    double meanZ = 0;     // mean decoded z
    GreenConvention green = GreenConvention::kUnknown;
    double greenConfidence = 0; // 0 (no idea) .. 1 (certain)
};

// Decodes texels as n = 2c − 1 (three channels at least; two-channel maps rebuild z).
NormalMapGuess guessNormalMap(const Image& image);

const char* toString(NormalMapKind kind);
const char* toString(GreenConvention green);

} // namespace meso
