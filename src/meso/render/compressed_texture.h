// Block-compressed maps on the GPU exactly as their DDS / KTX2 file holds them: every stored mip
// level uploaded with glCompressedTextureSubImage2D (RGTC1 for bc4, RGTC2 for bc5, BPTC for bc7
// and bc6h, S3TC for bc1–bc3, KHR ASTC LDR for astc), so `meso render` and `meso view` sample
// what an engine samples. Files keep row 0 at the top; GL's first row is v = 0 (texture.h), so
// the levels are flipped block by block on the CPU first (flippedVertically, exact). ASTC blocks
// cannot be mirrored (their partitions are hashed): they go up as the file holds them, and the
// shaders sample those textures at v' = 1 − v (MaterialBlock::mapTopRowFirst, lib/maps.glsl).
// bc4 in a colour slot reads as grey; bc5's blue is 0, and the shaders rebuild z
// (shaders/lib/maps.glsl); ASTC normal layouts are swizzled to the same (x, y, 0): xxxy's y from
// alpha, rg's blue forced to 0. Where the GL lacks a format the caller uploads the decoded texels.
#pragma once

#include <meso/core/result.h>
#include <meso/io/texture/block_texture.h>

#include <string>

namespace meso::render {

// `texture` with every level flipped for upload: an input error (naming `path`, the level and
// where known the block) where a level cannot be flipped exactly (a height over 4 that is not a
// multiple of 4, or a bc7 block whose flipped partition its mode lacks: maps/block_compression.h).
// ASTC textures come back as they are (topRowFirst).
Result<BlockTexture> flippedForUpload(const BlockTexture& texture, const std::string& path);

// Whether flippedForUpload leaves `texture`'s rows as the file holds them, top first (ASTC).
bool topRowFirst(const BlockTexture& texture);

// Whether this GL samples `texture`'s format: bc1–bc3 need GL_EXT_texture_compression_s3tc
// (and GL_EXT_texture_sRGB for sRGB ones, which every albedo slot is), ASTC needs
// GL_KHR_texture_compression_astc_ldr; the rest are core in 4.5. Needs a current context.
bool glSamples(const BlockTexture& texture, bool colourSlot);

// A new GL texture object holding `flipped` (flippedForUpload's result): trilinear where the file
// holds a chain, bilinear on its one level otherwise; repeat. The caller owns the id. 0 where
// !glSamples: upload the decoded texels instead.
unsigned uploadBlockTexture(const BlockTexture& flipped, bool greyColour);

} // namespace meso::render
