// DDS files (Microsoft's DirectDraw Surface, as Direct3D 10+ tools write it): the 128-byte header,
// the DX10 extension with the DXGI format, then every mip level's blocks, level 0 first.
//
// meso writes DXGI_FORMAT_BC4_UNORM (80), BC5_UNORM (83), BC7_UNORM (98) and BC7_UNORM_SRGB (99)
// with the DX10 header, DDSD_LINEARSIZE and DDSCAPS_MIPMAP | COMPLEX for chains. DDS has no
// key/value metadata: meso marks its files in the header's reserved words ("MESO", version 1,
// then the green convention and the content) so that `meso info` can report them. It reads the
// same DXGI formats and the legacy FourCCs other tools write for them: ATI1 / BC4U (bc4) and
// ATI2 / BC5U (bc5), as nvcompress does.
#pragma once

#include <meso/core/result.h>
#include <meso/io/block_texture.h>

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
