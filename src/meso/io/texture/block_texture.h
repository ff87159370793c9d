// Block-compressed textures as files: DDS (dds_file.h) and KTX2 (ktx2_file.h) hold a whole mip
// chain of BC4, BC5 or BC7 blocks (maps/block_compression.h) with meso's metadata. This module
// turns images into such a texture and back, and reads and writes either container by its
// signature or extension; image_io.h's readImage and writeImage route .dds and .ktx2 here.
#pragma once

#include <meso/core/image.h>
#include <meso/core/result.h>
#include <meso/maps/block_compression.h>

#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace meso {

struct BlockTexture {
    BlockFormat format = BlockFormat::kBc4;
    bool srgb = false; // bc7, bc1, bc2, bc3 or ASTC colour whose codes carry the sRGB curve
    std::vector<BlockImage> levels;              // level 0 first, each max(1, floor(size / 2^l))
    std::map<std::string, std::string> metadata; // meso's "meso:<key>" entries, unprefixed
    // bc1 stored as RGB only (KTX2's BC1_RGB formats): the transparent-black code of its
    // three-colour blocks is opaque black, as a GPU samples it.
    bool opaqueBc1 = false;
    // KTX2 only. Writing: supercompress every level with zstd at this level (1 .. 22); 0: none.
    int zstdLevel = 0;
    // Reading: "zstd" where the file's levels were supercompressed, else empty.
    std::string supercompression;
};

// Levels of a full chain of a width × height texture: 1 + floor(log2(max(width, height))).
int maxMipLevels(int width, int height);

// ".dds" or ".ktx2" (any case).
bool isBlockTextureExtension(const std::string& path);

// The block format a map gets without --format: bc4 for one channel and for one-channel map
// kinds (metadata "map" = height, ao, misses), bc5 for tangent-space normal maps (metadata
// "map" = normal, or an "encoding" other than float32 outside object space), bc7 otherwise.
BlockFormat defaultBlockFormat(const Image& image,
                               const std::map<std::string, std::string>& metadata);

// Encodes every level in `format`. bc5 takes tangent-space normal codes (c = n/2 + 1/2 in the
// first two channels): a usage error (naming `path`) for an image that is not one (a colour
// map, an object-space map), judged by the metadata where it says so, else by guessNormalMap.
// Metadata gains "format" = the block format name and, for bc5, "encoding" = "rg" (x and y
// stored, z rebuilt). ASTC stores tangent-space normal maps (by their metadata, as
// isTangentNormal's rule) in the engines' layout, "encoding" = "xxxy" (x in RGB, y in A), or in
// bc5's channels where the metadata already says "encoding" = "rg"; anything else as RGBA
// (`srgb` for colour). DDS holds no ASTC: writeBlockTexture refuses it.
// `bc7Quality`: the bc7 encoder's search effort.
Result<BlockTexture> encodeBlockTexture(std::span<const Image> levels, BlockFormat format,
                                        bool srgb, std::map<std::string, std::string> metadata,
                                        const std::string& path,
                                        Bc7Quality bc7Quality = Bc7Quality::kDefault);
// The same of one level of 8-bit codes: the bytes the Image of the same codes gets.
Result<BlockTexture> encodeBlockTexture(const CodeImage8& level, BlockFormat format, bool srgb,
                                        std::map<std::string, std::string> metadata,
                                        const std::string& path,
                                        Bc7Quality bc7Quality = Bc7Quality::kDefault);

// The normal-map layout of an ASTC texture by its metadata "encoding" ("xxxy": x in RGB, y in
// A; "rg"); kData for colour and for every other format.
BlockContent astcNormalLayout(const BlockTexture& texture);

// Every level decoded: bc4 one channel, bc7 and ASTC colour four, bc5 and ASTC normal layouts
// three (the rebuilt unit normal as codes c = n/2 + 1/2, the form of an rgb normal map). Input
// errors name `path` and the level.
Result<std::vector<Image>> decodeBlockTexture(const BlockTexture& texture, const std::string& path);

// Reads a DDS or KTX2 file, chosen by its first bytes. Input errors: truncated file or mip
// level, unknown or unsupported format (with its DXGI / Vulkan number), cube maps, arrays,
// volumes, supercompression other than zstd, a damaged zstd level, a KTX2 data format descriptor
// that does not match its vkFormat, sizes over kMaxImageSide, level sizes that do not halve.
Result<BlockTexture> readBlockTexture(const std::string& path);

// Writes `texture` to `temporaryPath` in the container of `reportedPath`'s extension (errors
// name reportedPath). Not atomic by itself: writeImage and writeMipChains rename the result.
Status writeBlockTexture(const std::string& temporaryPath, const std::string& reportedPath,
                         const BlockTexture& texture);

// True if the file starts with the DDS or KTX2 signature (hasKtx2Signature: KTX2's only).
bool hasBlockTextureSignature(const std::string& path);
bool hasKtx2Signature(const std::string& path);

} // namespace meso
