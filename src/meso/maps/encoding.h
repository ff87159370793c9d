// Normal-map encodings: how unit vectors become the values of an image file and back.
//
// encodeNormalMap turns an image of unit vectors (three channels, any space) into an image of
// codes ready for writeImage with ImageWriteOptions{.bits = encodingInfo(e).fileBits};
// decodeNormalMap reads such an image back into unit vectors. Integer encodings hold
// value = code / (2^fileBits − 1) in [0, 1]; float32 holds the vectors themselves in [−1, 1].
//
//   rgb8, rgb16   c = n/2 + 1/2 per channel (R = n_x/2 + 1/2), 8 or 16 bits; decode renormalizes
//   rgb10a2       the same with 10 bits (A2R10G10B10), alpha code 3; stored in a 16-bit file as
//                 code/1023, which a 10-bit decoder recovers exactly (round(v · 1023))
//   rg8, rg16     x and y only, z = sqrt(1 − x² − y²) rebuilt (tangent-space maps: z ≥ 0)
//   octN          octahedral (octahedral.h), two channels of N/2 bits: oct16 = 2×8, oct24 = 2×12
//                 (12-bit codes in a 16-bit file), oct32 = 2×16; "-precise" picks the best of the
//                 four neighbouring codes instead of rounding
//   float32       the vector, 32-bit float (needs .exr or .tif)
// Two-channel encodings are written as RGB with blue = 0: PNG's two-channel form is grey+alpha,
// which image libraries premultiply, corrupting the data.
#pragma once

#include <meso/core/image.h>
#include <meso/core/result.h>
#include <meso/maps/dither.h>

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace meso {

enum class Encoding {
    kRgb8,
    kRgb16,
    kRgb10a2,
    kRg8,
    kRg16,
    kOct16,
    kOct16Precise,
    kOct24,
    kOct24Precise,
    kOct32,
    kOct32Precise,
    kFloat32,
};

struct EncodingInfo {
    const char* name;  // "rgb8", "oct16-precise", ...
    int codeBits;      // bits of one quantized component (32 for float32)
    int fileBits;      // ImageWriteOptions::bits to store it: 8, 16 or 32
    int fileChannels;  // channels of the encoded image (3, or 4 for rgb10a2)
    bool twoComponent; // rg and oct: two stored components
    bool octahedral;
    bool precise; // octahedral with the best-of-four-codes encoder
};

const EncodingInfo& encodingInfo(Encoding encoding);
std::optional<Encoding> parseEncoding(std::string_view name);
// Every encoding, in declaration order.
std::vector<Encoding> allEncodings();
// Their names, for --help.
std::vector<std::string> encodingNames();
// The encoding's decode family: oct16-precise decodes as oct16 (same codes).
Encoding decodingEncoding(Encoding encoding);

// Encodes `normals` (three channels or more, first three used; vectors need not be exactly unit,
// zero or non-finite vectors encode as +Z). `dither` applies to 8-bit encodings (rgb8, rg8,
// oct16) and is ignored by the others and by the precise encoders. rg encodings clamp z < 0 to
// the equator (they hold hemispheres only). Deterministic at any thread count.
Image encodeNormalMap(const Image& normals, Encoding encoding, Dither dither = Dither::kNone);

// Encodes one row: `count` texels of `normals` (3 floats each) starting at texel (x0, y) (for the
// dither pattern) into `codes` (encodingInfo(e).fileChannels floats each). The building block of
// encodeNormalMap and of fused producers (height2normal, the baker).
void encodeNormalRow(const float* normals, int count, int x0, int y, Encoding encoding,
                     Dither dither, float* codes);

// Decodes codes into unit vectors (three channels). Integer encodings snap each value to its
// code first, so values read from a file decode exactly as written. Errors (naming `path` and
// the texel): values outside [0, 1] (integer encodings) or a zero-length vector (float32 and
// rgb), fewer channels than the encoding stores.
Result<Image> decodeNormalMap(const Image& codes, Encoding encoding, const std::string& path = {});

// One vector through an encoding and back (encode then decode), for error tables and tests.
glm::vec3 roundTripNormal(const glm::vec3& n, Encoding encoding);

} // namespace meso
