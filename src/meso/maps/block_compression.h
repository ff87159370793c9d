// Block compression: the fixed-rate 4×4-texel formats GPUs sample directly (BC4, BC5, BC7 of
// Direct3D 10/11, the same bits as Vulkan's and OpenGL's RGTC and BPTC). An image becomes a grid of
// ceil(W/4) × ceil(H/4) blocks, row-major, the top row of blocks first (texel row 0 at the top, as
// meso's images and DDS/KTX2 files hold them). Texels past the image's edge in the last block row
// or column are padding: the encoder fills them with the nearest edge texel, so they cost no
// precision, and the decoder drops them (the true size travels with the blocks).
//
//   bc4  one channel, 8 bytes a block (4 bits a texel): two 8-bit endpoints, 3-bit indices
//   bc5  two bc4 blocks (x then y), 16 bytes; meso's tangent-space normals, z rebuilt as the rg
//        encodings do (z = sqrt(1 − x² − y²)); endpoints and indices are chosen for the angle
//        between the source normal and the rebuilt one (bc4_bc5.cpp)
//   bc7  RGBA, 16 bytes (8 bits a texel): all eight modes decoded (bc7_decode.cpp); the
//        encoder searches modes 0-7 and their partitions at three quality levels
//        (bc7_encode.cpp); the first, mode-6-only encoder stays as the baseline
//        (bc7_mode6_encode.cpp)
//   bc1  RGB with one-bit alpha, 8 bytes (DXT1): two RGB565 endpoints, 2-bit indices; alpha
//        below 0.5 is cut out (bc1_bc3.cpp decodes, bc1_bc3_encode.cpp encodes)
//   bc3  RGBA, 16 bytes (DXT5): a bc4 alpha block then a bc1 colour block of four colours
//   bc6h, bc6h_sf  HDR RGB as half floats (unsigned, signed), 16 bytes: all 14 modes decoded
//        (bc6h.cpp), the one-region modes 11 .. 14 encoded (bc6h_encode.cpp)
//
// Encoders run in parallel over rows of blocks with a fixed grain; each block depends only on its
// own texels, so the bytes are the same at any thread count. Decoders give the exact values of
// the formats' integer palettes as floats in [0, 1] (D3D's "unorm" conversion, code / 255).
#pragma once

#include <meso/core/code_image.h>
#include <meso/core/image.h>
#include <meso/core/result.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace meso {

// bc2 is read (other tools' colour textures) but not written. The ASTC formats (LDR, 16 bytes a
// block of W × H texels, maps/astc.h) are written and read through libastcenc. New formats go
// at the end.
enum class BlockFormat {
    kBc4,
    kBc5,
    kBc7,
    kBc1,
    kBc2,
    kBc3,
    kBc6h,
    kBc6hSigned,
    kAstc4x4,
    kAstc5x4,
    kAstc5x5,
    kAstc6x5,
    kAstc6x6,
    kAstc8x5,
    kAstc8x6,
    kAstc8x8,
    kAstc10x5,
    kAstc10x6,
    kAstc10x8,
    kAstc10x10,
    kAstc12x10,
    kAstc12x12,
};

struct BlockFormatInfo {
    const char* name;  // "bc4", "bc5", "bc7", "bc1", "bc2", "bc3", "bc6h", "bc6h_sf", "astc4x4" ..
    int bytesPerBlock; // 8 or 16
    int channels;      // channels the format stores (decodeBlocks' output): 1, 2, 3 or 4
    bool encodable;    // meso writes it (encodeBlocks)
    int blockWidth = 4, blockHeight = 4; // texels a block covers (ASTC: 4 to 12)
};

const BlockFormatInfo& blockFormatInfo(BlockFormat format);
std::optional<BlockFormat> parseBlockFormat(std::string_view name);
std::vector<std::string> blockFormatNames(); // the formats meso writes, for --help
// Colour formats whose codes may carry the sRGB curve (DDS and KTX2 have _SRGB variants).
inline bool hasSrgbVariant(BlockFormat format) {
    return format == BlockFormat::kBc7 || format == BlockFormat::kBc1 ||
           format == BlockFormat::kBc2 || format == BlockFormat::kBc3;
}
// The half-float formats: values are unbounded (BC6H_SF16 also negative), not codes in [0, 1].
inline bool isHdrFormat(BlockFormat format) {
    return format == BlockFormat::kBc6h || format == BlockFormat::kBc6hSigned;
}
inline double bitsPerTexel(BlockFormat format) {
    const BlockFormatInfo& info = blockFormatInfo(format);
    return info.bytesPerBlock * 8.0 / (info.blockWidth * info.blockHeight);
}
inline bool isAstc(BlockFormat format) {
    return format >= BlockFormat::kAstc4x4 && format <= BlockFormat::kAstc12x12;
}

// One level of blocks: `bytes` holds blocksWide() × blocksHigh() blocks of the format.
struct BlockImage {
    BlockFormat format = BlockFormat::kBc4;
    int width = 0, height = 0; // true size in texels (need not be a multiple of 4)
    std::vector<uint8_t> bytes;

    int blocksWide() const {
        const int side = blockFormatInfo(format).blockWidth;
        return (width + side - 1) / side;
    }
    int blocksHigh() const {
        const int side = blockFormatInfo(format).blockHeight;
        return (height + side - 1) / side;
    }
    bool operator==(const BlockImage& other) const = default;
};

// Bytes of one level of `width` × `height` texels.
size_t blockLevelBytes(BlockFormat format, int width, int height);

// How hard the bc7 encoder searches (bc7_encode.cpp; speed and PSNR per level in
// docs/PERFORMANCE.md). Every level picks, per block, the candidate of least squared RGBA error,
// and writes a block of one colour exactly.
//   fast     mode 6, mode 5, and modes 1 and 3 (7 where alpha varies) on the one partition the
//            cheap estimate ranks best; one p-bit choice, one refit
//   default  also modes 4 and 5 with every rotation and index selection, the best 4 two-subset
//            partitions and, for opaque blocks, the best 2 of modes 0 and 2; two p-bit choices,
//            two refits
//   slow     the best 16 two-subset and 8 three-subset partitions, every p-bit choice, three
//            refits and a ±1 search on every quantized endpoint
enum class Bc7Quality { kFast, kDefault, kSlow };
std::optional<Bc7Quality> parseBc7Quality(std::string_view name); // "fast", "default", "slow"
const char* bc7QualityName(Bc7Quality quality);

// What the values are, which decides the error an encoder minimizes.
enum class BlockContent {
    kData,            // per-channel values in [0, 1] (heights, AO, roughness, colour codes)
    kTangentNormal,   // bc5: codes c = n/2 + 1/2 of x and y in channels 0 and 1; error = angle.
                      // ASTC stores them as engines do: x in R, G and B, y in A (astcenc's rrrg)
    kTangentNormalRg, // ASTC only: x in R, y in G (B 0, A 1), the layout of BC5's channels
};

// Encodes `image` (values in [0, 1], clamped; sRGB colour already encoded by the caller) in an
// encodable format.
// bc4 reads channel 0, bc5 channels 0 and 1, bc7, bc1 and bc3 all four (grey images fill RGB
// from channel 0, missing alpha is 1), bc6h and bc6h_sf RGB as they are (not clamped: linear
// HDR values; bc6h takes negatives as 0). Deterministic at any thread count.
// `bc7Quality` is the search effort of bc7 (unused by the other formats).
BlockImage encodeBlocks(const Image& image, BlockFormat format,
                        BlockContent content = BlockContent::kData,
                        Bc7Quality bc7Quality = Bc7Quality::kDefault);
// The same from 8-bit codes: the bytes encodeBlocks gives the Image of the same codes.
BlockImage encodeBlocks(const CodeImage8& codes, BlockFormat format,
                        BlockContent content = BlockContent::kData,
                        Bc7Quality bc7Quality = Bc7Quality::kDefault);

// The stored values, blockFormatInfo(format).channels channels, exact (code / 255 of the
// formats' palettes; bc6h the half floats, reserved modes as 0). An input error (naming `path`)
// for a byte count that does not match the size. Every bc7 block decodes (the reserved mode
// byte 0 as (0, 0, 0, 0), as Direct3D says).
Result<Image> decodeBlocks(const BlockImage& blocks, const std::string& path = {});

// Unit tangent-space normals (three channels) from decoded bc5 values (two channels): x, y
// = 2c − 1, z = sqrt(max(0, 1 − x² − y²)), renormalized, as maps/encoding.h's rg decode.
Image normalsFromBc5(const Image& decoded);

// The same vectors as codes c = n/2 + 1/2 in three channels (what an rgb map file would hold),
// the form every reader of normal-map images takes.
Image rgbCodesFromBc5(const Image& decoded);

// The level with its rows in reverse order (row 0 at the bottom, as OpenGL's uploads take it),
// block by block, exactly. Possible when the height is a multiple of 4 or below 4 (every level
// of a power-of-two chain); an input error otherwise, for the bc7 blocks permuteBc7Rows cannot
// flip (naming the block, its mode and partition), and for bc6h (its partitions and anchor
// rules do not survive a flip).
Result<BlockImage> flippedVertically(const BlockImage& blocks, const std::string& path = {});

// --- one block (bc4_bc5.cpp, bc7.cpp) ------------------------------------------------------

// 16 texels in row order; `weights` scale each texel's squared error (bc4 with a metric).
void encodeBc4Block(const float values[16], const float weights[16], uint8_t out[8]);
void decodeBc4Block(const uint8_t block[8], float out[16]);
// x and y codes of 16 tangent-space normals (c = n/2 + 1/2).
void encodeBc5NormalBlock(const float x[16], const float y[16], uint8_t out[16]);
// The same for `count` blocks at once (1 .. kBc5GroupBlocks, fitted in vector lanes by
// bc5_encode.cpp), block b's texel t at xy[0][t][b] (x) and xy[1][t][b] (y); lanes past `count`
// should repeat a block. 16 bytes of each block out, those encodeBc5NormalBlock gives it alone.
constexpr int kBc5GroupBlocks = 16;
struct Bc5Lanes {
    float xy[2][16][kBc5GroupBlocks];
};
void encodeBc5NormalLanes(const Bc5Lanes& lanes, int count, uint8_t* out);
// 16 RGBA texels in [0, 1] (clamped, rounded to 8-bit codes). `imageRows`: the rows of the
// image the block holds where the image is under 4 texels high (the rest is padding), so that
// the encoder keeps to partitions that permuteBc7Rows flips exactly at that height.
void encodeBc7Block(const float rgba[64], uint8_t out[16],
                    Bc7Quality quality = Bc7Quality::kDefault, int imageRows = 4);
// The first encoder: mode 6 for every block (the benchmarks' baseline).
void encodeBc7Mode6Block(const float rgba[64], uint8_t out[16]);
// RGBA in [0, 1]; bc1 cuts out alpha < 0.5, bc3 keeps alpha as a bc4 block (bc1_bc3_encode.cpp).
void encodeBc1Block(const float rgba[64], uint8_t out[8]);
void encodeBc3Block(const float rgba[64], uint8_t out[16]);
// The same for `count` blocks at once (1 .. kBc1Bc3GroupBlocks; the encoder fits that many in
// vector lanes), block b's texel t channel c at rgba[c][t][b] (lanes past `count` should repeat
// a block: they are fitted and dropped); 8 (bc1) or 16 (bc3) bytes of each block out. Each
// block's bytes are those encodeBc1Block / encodeBc3Block give it alone.
constexpr int kBc1Bc3GroupBlocks = 16;
struct ColourLanes {
    float rgba[4][16][kBc1Bc3GroupBlocks];
};
void encodeBc1Lanes(const ColourLanes& lanes, int count, uint8_t* out);
void encodeBc3Lanes(const ColourLanes& lanes, int count, uint8_t* out);
// 16 RGB texels (linear, half-float range) in modes 11 .. 14 (bc6h_encode.cpp).
void encodeBc6hBlock(const float rgb[48], bool isSigned, uint8_t out[16]);
// Sixteen RGB texels, every mode; reserved modes give 0 (bc6h.cpp).
void decodeBc6hBlock(const uint8_t block[16], bool isSigned, float rgb[48]);
// Decoders of the S3TC formats (bc1_bc3.cpp), RGBA out.
void decodeBc1Block(const uint8_t block[8], float rgba[64]);
void decodeBc2Block(const uint8_t block[16], float rgba[64]);
void decodeBc3Block(const uint8_t block[16], float rgba[64]);
void permuteBc1Rows(uint8_t block[8], const int rowOf[4]);      // the colour indices
void permuteBc2AlphaRows(uint8_t block[8], const int rowOf[4]); // BC2's explicit alpha
// Any of the eight modes, and the reserved mode (byte 0 zero) as (0, 0, 0, 0).
void decodeBc7Block(const uint8_t block[16], float rgba[64]);
// The mode of a bc7 block (0..7), or -1 for the reserved all-zero first byte.
int bc7BlockMode(const uint8_t block[16]);
// Texel row r of the block moves to row rowOf[r] (a permutation of 0..3).
void permuteBc4Rows(uint8_t block[8], const int rowOf[4]);
// BC7, exact for every mode: the rows of the result below `visibleRows` (padding past the
// image's edge) may hold anything. Partitioned blocks take the partition whose pattern is the
// moved one (subsets renumbered, endpoints swapped where an anchor's index needs it); false, and
// the block unchanged, where the mode's table has no such partition. For the full flip of a 4-row
// block (rowOf = 3, 2, 1, 0) those are partitions 62 and 63 of modes 1, 3 and 7, 14 and 15 of
// mode 0, and 31, 32, 59, 62 and 63 of mode 2 (bc7_decode_test.cpp enumerates them); levels of
// height 2 and 3 refuse more, since only the visible rows must match.
bool permuteBc7Rows(uint8_t block[16], const int rowOf[4], int visibleRows = 4);

} // namespace meso
