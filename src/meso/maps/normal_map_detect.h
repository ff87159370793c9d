// Tells what kind of map an image is: a tangent-space normal map (vectors near +Z), an
// object-space normal map (unit vectors in all directions), or not a normal map; and for
// tangent-space maps, which green-channel convention it follows.
#pragma once

#include <meso/core/code_image.h>
#include <meso/core/image.h>

#include <string>

namespace meso {

enum class NormalMapKind { kNotNormalMap, kTangentSpace, kObjectSpace };
enum class GreenConvention { kUnknown, kOpenGl, kDirectX };

struct NormalMapGuess {
    NormalMapKind kind = NormalMapKind::kNotNormalMap;
    double unitShare = 0;    // share of content texels whose decoded vector has length 1 ± 0.1
    double contentShare = 1; // share of texels counted as content (not background)
    double meanZ = 0;        // mean decoded z
    GreenConvention green = GreenConvention::kUnknown;
    double greenConfidence = 0; // 0 (no idea) .. 1 (certain)
};

// Below this confidence the green convention is reported as unknown.
inline constexpr double kMinGreenConfidence = 0.05;

// Decodes texels as n = 2c − 1 (three channels at least; two-channel maps rebuild z). Only
// content texels count: a constant background (the most common of the corner texels' values,
// when it is no unit vector and fills at least 1% of the map, such as a bake's uncovered
// texels) is left out. A map is a normal map when 90% of its content texels decode to length
// 1 ± 0.1; tangent-space when 99% of them have z > 0 and the mean z exceeds 0.5, object-space
// otherwise; not a normal map when it has no content texels. For tangent-space maps, the
// green convention is the one under which the implied gradient field has the smaller mean
// (RMS) curl, with confidence (c_other − c_chosen) / (c_other + c_chosen) in [0, 1]; unknown
// (confidence below kMinGreenConfidence) for maps without mixed derivatives, such as ramps.
NormalMapGuess guessNormalMap(const Image& image);
// The same of 8-bit codes: the guess the Image of the same codes gets, exactly.
NormalMapGuess guessNormalMap(const CodeImage8& codes);

const char* toString(NormalMapKind kind);
const char* toString(GreenConvention green);

} // namespace meso
