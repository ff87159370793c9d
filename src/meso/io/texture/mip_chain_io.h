// Mip chains on disk. OpenEXR (tiled, MIPMAP_LEVELS, ROUND_DOWN), TIFF (reduced-resolution
// subimages), DDS and KTX2 (block-compressed, block_texture.h) hold every level in one file, which
// texture tools and OpenImageIO's texture system read as a mip-mapped texture; other formats get
// one file per level, `<stem>_mip<L><ext>`. Pixel types, sRGB handling and "meso:<key>" metadata
// follow writeImage (image_io.h).
#pragma once

#include <meso/core/image.h>
#include <meso/core/result.h>
#include <meso/io/image/image_io.h>

#include <span>
#include <string>
#include <vector>

namespace meso {

// True for the extensions that hold every level in one file (.exr, .tif, .tiff, .dds, .ktx2).
bool holdsMipLevels(const std::string& path);

// The files a chain of `levelCount` levels written to `path` occupies, level 0 first (one name
// for formats that hold levels).
std::vector<std::string> mipChainFiles(const std::string& path, int levelCount);

// `path` with `suffix` inserted before the extension: ("out/n.exr", "_lobe1") -> "out/n_lobe1.exr".
std::string withStemSuffix(const std::string& path, const std::string& suffix);

// One chain to write: its levels (level l of size max(1, floor(size / 2^l)), as mipLevelSize
// gives), target path and options.
struct MipChainOutput {
    std::string path;
    std::vector<Image> levels;
    ImageWriteOptions options;
};

// Writes every chain, all or nothing: each file goes to a temporary name first, and the
// targets are replaced only once every file of every chain has been written. An output error
// for an unknown extension, a channel count the format cannot hold (Radiance HDR: exactly 3),
// levels whose sizes do not halve as mipLevelSize says, or a writer failure.
Status writeMipChains(std::span<const MipChainOutput> chains);

// Every level stored in one file (.exr or .tif with levels, .dds and .ktx2 decoded as
// decodeBlockTexture gives them; any other image gives one level), as linear float32.
Result<std::vector<Image>> readMipLevels(const std::string& path);

} // namespace meso
