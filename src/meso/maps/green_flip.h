// Green-channel convention change between OpenGL (+Y up, glTF, Blender) and DirectX (+Y down,
// Unreal, 3ds Max) tangent-space normal maps: negate n.y. An involution: flipping twice gives
// the same bits back.
#pragma once

#include <meso/core/code_image.h>
#include <meso/core/image.h>
#include <meso/maps/encoding.h>

namespace meso {

// Negates channel 1 of every texel of decoded normals (three channels or more).
void flipGreen(Image& normals);

// The same flip on encoded codes (encodeNormalMap's output), exactly, without decoding: rgb and
// rg codes c ↦ (2^b − 1) − c; octahedral codes c_y ↦ 2M − c_y (folding commutes with y ↦ −y);
// float32 negates. Re-encoding decoded vectors instead would move other channels by a code
// where the decoder's renormalization shifts them.
void flipGreenCodes(Image& codes, Encoding encoding);
// rgb8 codes: green c becomes 255 − c, as flipGreenCodes(…, kRgb8) on the same codes as floats.
void flipGreenCodes(CodeImage8& codes);

} // namespace meso
