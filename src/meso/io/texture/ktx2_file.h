// KTX2 files (Khronos KTX 2.0): the identifier, the header with the Vulkan format, the level
// index, a data format descriptor (Khronos Data Format 1.3, one basic block: colour model
// KHR_DF_MODEL_BC1A / BC3 / BC4 / BC5 / BC6H / BC7 / ASTC, the format's texel block, one sample
// per stored channel group), the key/value data, then the levels, smallest first, each aligned
// to lcm(block size, 4) (to 1 when supercompressed).
//
// meso writes VK_FORMAT_BC4_UNORM_BLOCK (139), BC5_UNORM_BLOCK (141), BC7_UNORM_BLOCK (145),
// BC7_SRGB_BLOCK (146), BC1_RGBA_UNORM / SRGB_BLOCK (133, 134), BC3_UNORM / SRGB_BLOCK (137,
// 138), BC6H_UFLOAT_BLOCK (143), BC6H_SFLOAT_BLOCK (144) and VK_FORMAT_ASTC_<W>x<H>_UNORM /
// SRGB_BLOCK (157 .. 184), the keys KTXorientation = "rd" (row 0 at the top, as meso's images)
// and KTXwriter, and every metadata entry as "meso:<key>" (encoding, green, map, ...), sorted by
// key as the specification requires. With BlockTexture::zstdLevel, supercompressionScheme 2:
// each level is one Zstandard frame, its index entry holding the frame's byteLength and the
// level's uncompressedByteLength; the descriptor is the same as without. It reads the same
// formats, uncompressed or zstd, and checks what the specification requires: the descriptor
// matches vkFormat (colour model, transfer function, texel block, bytes a block), every level's
// inflated size matches its size, levels lie inside the file at their alignment, zstd frames
// inflate exactly.
#pragma once

#include <meso/core/result.h>
#include <meso/io/texture/block_texture.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace meso {

bool hasKtx2Signature(std::span<const uint8_t> bytes);

std::vector<uint8_t> ktx2FileBytes(const BlockTexture& texture);

// Errors name `path`: see readBlockTexture (block_texture.h).
Result<BlockTexture> parseKtx2File(std::span<const uint8_t> bytes, const std::string& path);

} // namespace meso
