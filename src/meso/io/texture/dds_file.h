// DDS files (Microsoft's DirectDraw Surface, as Direct3D 10+ tools write it): the 128-byte header,
// the DX10 extension with the DXGI format, then every mip level's blocks, level 0 first.
//
// meso writes DXGI_FORMAT_BC4_UNORM (80), BC5_UNORM (83), BC7_UNORM (98), BC7_UNORM_SRGB (99),
// BC1_UNORM_SRGB (72), BC3_UNORM_SRGB (78), BC6H_UF16 (95) and BC6H_SF16 (96) with the DX10
// header, linear BC1 and BC3 with the legacy FourCCs DXT1 and DXT5 (readable without the DX10
// header, as DirectXTex writes them), DDSD_LINEARSIZE and DDSCAPS_MIPMAP | COMPLEX for chains. DDS
// has no key/value metadata: meso marks its files in the header's reserved words ("MESO", version
// 1, then the green convention and the content) so that `meso info` can report them. It reads the
// same DXGI formats (and BC1–BC3's linear and sRGB forms) and the legacy FourCCs other tools
// write: ATI1 / BC4U (bc4), ATI2 / BC5U (bc5), DXT1, DXT2 / DXT3, DXT4 / DXT5.
#pragma once

#include <meso/core/result.h>
#include <meso/io/texture/block_texture.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace meso {

bool hasDdsSignature(std::span<const uint8_t> bytes);

// The bytes of a DDS file before its first level; the levels' bytes follow as they are, in
// order, so a writer need not copy the blocks.
std::vector<uint8_t> ddsFileHeader(const BlockTexture& texture);

// Errors name `path`: see readBlockTexture (block_texture.h).
Result<BlockTexture> parseDdsFile(std::span<const uint8_t> bytes, const std::string& path);

} // namespace meso
