// Image files: PNG 8/16-bit through meso's own codec (png_file.h); TGA, TIFF 8/16/32, OpenEXR
// half/float, HDR and JPEG (in) through OpenImageIO, in a module loaded on first use
// (oiio_backend.h). Pixels arrive as linear float32; colour data (albedo) is read with
// ColorSpace::kSrgb, which undoes the sRGB curve on the first three channels of integer files.
// Normal, height and displacement maps are data and are read and written as-is (kLinear).
// DDS and KTX2 hold block-compressed mip chains (block_texture.h): written by extension in the
// block format ImageWriteOptions names (else defaultBlockFormat's choice for the map), read as
// their decoded level 0 (readMipLevels in mip_chain_io.h gives every level).
#pragma once

#include <meso/core/code_image.h>
#include <meso/core/image.h>
#include <meso/core/result.h>
#include <meso/maps/block_compression.h>

#include <map>
#include <optional>
#include <span>
#include <string>

namespace meso {

enum class ColorSpace { kLinear, kSrgb };

// Largest images meso decodes: either side over 32768, or over 4 GiB as float32, is refused.
inline constexpr int kMaxImageSide = 32768;
inline constexpr uint64_t kMaxImageBytes = 4ull << 30;
// An image over 64 MB as float32 that declares more than 65536 float32 bytes per byte of its
// file is refused as damaged (codecs reach about 4000 on flat images; fax-coded or DWA-coded
// flat images, which go further, are the files this refuses).
inline constexpr uint64_t kMaxDecodedPerFileByte = 65536;
inline constexpr uint64_t kMinRatioCheckedBytes = 64ull << 20;

struct ImageFileInfo {
    std::string format;     // OpenImageIO's format name: "png", "openexr", "tiff", ...
    int bitsPerChannel = 8; // 8, 16 or 32 (float files report 16 for half, 32 for float)
    bool isFloat = false;
    std::string colorSpaceTag;                   // the file's "oiio:ColorSpace" where it states one
    std::map<std::string, std::string> metadata; // what meso wrote: "meso:*" attributes, unprefixed
    std::string blockFormat; // DDS / KTX2: "bc4", "bc5", "bc7", "astc6x6", ...; empty otherwise
    std::string supercompression; // KTX2: "zstd" where its levels are supercompressed
    int mipLevels = 1;            // levels the file holds (DDS / KTX2; 1 for other files)
};

struct LoadedImage {
    Image image;
    ImageFileInfo info;
    CodeImage8 codes8; // readImageCodes8 only: the 8-bit codes, in place of `image`
};

Result<LoadedImage> readImage(const std::string& path, ColorSpace space = ColorSpace::kLinear);

// readImage, except that an 8-bit PNG comes back as its codes in `codes8`, `image` empty (as
// stored: linear, no curve undone). For paths that work on codes, such as block compression.
Result<LoadedImage> readImageCodes8(const std::string& path);

// readImage of an image held in memory (a texture embedded in a GLB), `name` naming it in
// errors. The bytes go into a memory file that the readers (and meso's image reader process)
// take as they take a file: nothing is written to disk. Formats are told by their signature
// (PNG, JPEG, TIFF, OpenEXR, HDR, DDS, KTX2).
Result<LoadedImage> readImageBytes(std::span<const unsigned char> bytes, const std::string& name,
                                   ColorSpace space = ColorSpace::kLinear);

struct ImageWriteOptions {
    int bits = 8; // 8 or 16 (integer formats), 16 (half) or 32 (float)
    ColorSpace space = ColorSpace::kLinear;
    std::map<std::string, std::string> metadata; // stored as "meso:<key>" where the format allows
    // .dds / .ktx2: the block format; unset, defaultBlockFormat (block_texture.h) picks one by
    // the map's kind (bc5 tangent-space normals, bc4 one channel, bc7 colour). `bits` is unused.
    std::optional<BlockFormat> blockFormat;
    Bc7Quality bc7Quality = Bc7Quality::kDefault; // bc7's search effort (block_compression.h)
    int zstdLevel = 0; // .ktx2: zstd supercompression level of every mip level (0: none)
};

// Writes atomically (temporary file beside the target, then rename). The format follows the
// extension. Integer formats round to nearest and clamp to [0, 1]; dithering is the caller's
// business (maps/encoding.h). A bc5 request for a map that is not a tangent-space normal map is
// a usage error.
Status writeImage(const std::string& path, const Image& image, const ImageWriteOptions& options);

// writeImage's encoder without the atomic rename, for writers that manage their own temporary
// files (mip_chain_io): writes `levels` (one, or a whole chain where the format holds levels)
// to `temporaryPath` in the format of `reportedPath`'s extension. `mipChain` tags each level
// with "meso:mip_level" (firstLevel + i) and "meso:mip_levels" (levelCount).
Status writeImageFile(const std::string& temporaryPath, const std::string& reportedPath,
                      std::span<const Image> levels, const ImageWriteOptions& options,
                      bool mipChain, int firstLevel, int levelCount);

// True if the extension names a format meso can write.
bool isWritableImageExtension(const std::string& path);

} // namespace meso
