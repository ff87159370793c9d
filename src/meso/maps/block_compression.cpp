#include <meso/maps/block_compression.h>

#include <meso/core/check.h>
#include <meso/core/huge_pages.h>
#include <meso/core/parallel.h>
#include <meso/maps/bc7_block.h>
#include <meso/maps/astc.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace meso {

namespace {

constexpr BlockFormatInfo kInfos[] = {
    {"bc4", 8, 1, true},
    {"bc5", 16, 2, true},
    {"bc7", 16, 4, true},
    {"bc1", 8, 4, true},
    {"bc2", 16, 4, false},
    {"bc3", 16, 4, true},
    {"bc6h", 16, 3, true},
    {"bc6h_sf", 16, 3, true},
    {"astc4x4", 16, 4, true, 4, 4},
    {"astc5x4", 16, 4, true, 5, 4},
    {"astc5x5", 16, 4, true, 5, 5},
    {"astc6x5", 16, 4, true, 6, 5},
    {"astc6x6", 16, 4, true, 6, 6},
    {"astc8x5", 16, 4, true, 8, 5},
    {"astc8x6", 16, 4, true, 8, 6},
    {"astc8x8", 16, 4, true, 8, 8},
    {"astc10x5", 16, 4, true, 10, 5},
    {"astc10x6", 16, 4, true, 10, 6},
    {"astc10x8", 16, 4, true, 10, 8},
    {"astc10x10", 16, 4, true, 10, 10},
    {"astc12x10", 16, 4, true, 12, 10},
    {"astc12x12", 16, 4, true, 12, 12},
};

// The 4×4 texels of block (bx, by) as RGBA, edges clamped into the image: grey fills RGB,
// grey + alpha keeps its alpha, a missing alpha is 1.
template <class Texels>
void gatherBlock(const Texels& image, int bx, int by, int channels, float* out) {
    const int c = image.channels();
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const auto* p = image.pixel(std::min(bx * 4 + x, image.width() - 1),
                                        std::min(by * 4 + y, image.height() - 1));
            float* o = out + (y * 4 + x) * channels;
            for (int k = 0; k < channels; ++k)
                o[k] = k < 3    ? sampleValue(p[c < 3 ? 0 : k])
                       : c == 4 ? sampleValue(p[3])
                       : c == 2 ? sampleValue(p[1])
                                : 1.0f;
        }
}

// Blocks bx0 .. bx0 + count − 1 of row `by` in the bc1 / bc3 encoders' lanes, as gatherBlock
// reads them; the lanes past `count` repeat the last block.
template <class Texels>
void gatherColourLanes(const Texels& image, int bx0, int by, int count, ColourLanes& lanes) {
    const int c = image.channels();
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            for (int b = 0; b < kBc1Bc3GroupBlocks; ++b) {
                const int bx = bx0 + std::min(b, count - 1);
                const auto* p = image.pixel(std::min(bx * 4 + x, image.width() - 1),
                                            std::min(by * 4 + y, image.height() - 1));
                const int t = y * 4 + x;
                for (int k = 0; k < 3; ++k) lanes.rgba[k][t][b] = sampleValue(p[c < 3 ? 0 : k]);
                lanes.rgba[3][t][b] = c == 4   ? sampleValue(p[3])
                                      : c == 2 ? sampleValue(p[1])
                                               : 1.0f;
            }
}

// Blocks bx0 .. bx0 + count − 1 of row `by` in the bc5 normal encoder's lanes: x from the first
// channel, y from the second (grey: the first again); the lanes past `count` repeat the last block.
template <class Texels>
void gatherNormalLanes(const Texels& image, int bx0, int by, int count, Bc5Lanes& lanes) {
    const int second = std::min(1, image.channels() - 1);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            for (int b = 0; b < kBc5GroupBlocks; ++b) {
                const int bx = bx0 + std::min(b, count - 1);
                const auto* p = image.pixel(std::min(bx * 4 + x, image.width() - 1),
                                            std::min(by * 4 + y, image.height() - 1));
                lanes.xy[0][y * 4 + x][b] = sampleValue(p[0]);
                lanes.xy[1][y * 4 + x][b] = sampleValue(p[second]);
            }
}

template <class Texels>
void encodeOne(const Texels& image, BlockFormat format, BlockContent content, Bc7Quality quality,
               int bx, int by, uint8_t* out) {
    static const float kOnes[16] = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
    switch (format) {
    case BlockFormat::kBc4: {
        float v[16];
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x)
                v[y * 4 + x] = sampleValue(*image.pixel(std::min(bx * 4 + x, image.width() - 1),
                                                        std::min(by * 4 + y, image.height() - 1)));
        encodeBc4Block(v, kOnes, out);
        break;
    }
    case BlockFormat::kBc5: {
        float x[16], y[16];
        const int second = std::min(1, image.channels() - 1);
        for (int ty = 0; ty < 4; ++ty)
            for (int tx = 0; tx < 4; ++tx) {
                const auto* p = image.pixel(std::min(bx * 4 + tx, image.width() - 1),
                                            std::min(by * 4 + ty, image.height() - 1));
                x[ty * 4 + tx] = sampleValue(p[0]), y[ty * 4 + tx] = sampleValue(p[second]);
            }
        if (content == BlockContent::kTangentNormal) {
            encodeBc5NormalBlock(x, y, out);
        } else {
            encodeBc4Block(x, kOnes, out);
            encodeBc4Block(y, kOnes, out + 8);
        }
        break;
    }
    case BlockFormat::kBc7: {
        float rgba[64];
        gatherBlock(image, bx, by, 4, rgba);
        encodeBc7Block(rgba, out, quality, std::min(image.height(), 4));
        break;
    }
    case BlockFormat::kBc6h:
    case BlockFormat::kBc6hSigned: {
        float rgb[48];
        gatherBlock(image, bx, by, 3, rgb);
        encodeBc6hBlock(rgb, format == BlockFormat::kBc6hSigned, out);
        break;
    }
    default:
        MESO_CHECK(false, "encodeOne: not a 4×4 format meso writes one block at a time (bc1 and "
                          "bc3 go in groups, bc2 is read only)");
    }
}

} // namespace

const BlockFormatInfo& blockFormatInfo(BlockFormat format) { return kInfos[int(format)]; }

std::optional<BlockFormat> parseBlockFormat(std::string_view name) {
    for (int i = 0; i < int(std::size(kInfos)); ++i)
        if (name == kInfos[i].name) return BlockFormat(i);
    return std::nullopt;
}

std::vector<std::string> blockFormatNames() {
    std::vector<std::string> names;
    for (const BlockFormatInfo& info : kInfos)
        if (info.encodable) names.emplace_back(info.name);
    return names;
}

size_t blockLevelBytes(BlockFormat format, int width, int height) {
    const BlockFormatInfo& info = blockFormatInfo(format);
    return size_t((width + info.blockWidth - 1) / info.blockWidth) *
           size_t((height + info.blockHeight - 1) / info.blockHeight) * size_t(info.bytesPerBlock);
}

namespace {

template <class Texels>
BlockImage encodeAll(const Texels& image, BlockFormat format, BlockContent content,
                     Bc7Quality quality) {
    MESO_CHECK(!image.empty(), "encodeBlocks needs an image");
    BlockImage blocks;
    blocks.format = format;
    blocks.width = image.width();
    blocks.height = image.height();
    const size_t bytes = blockLevelBytes(format, image.width(), image.height());
    reserveHugePages(blocks.bytes, bytes);
    blocks.bytes.resize(bytes);
    const size_t blockBytes = size_t(blockFormatInfo(format).bytesPerBlock);
    const int wide = blocks.blocksWide();
    const bool colour = format == BlockFormat::kBc1 || format == BlockFormat::kBc3;
    const bool normals = format == BlockFormat::kBc5 && content == BlockContent::kTangentNormal;
    parallelFor(size_t(blocks.blocksHigh()), 4, [&](size_t begin, size_t end) {
        for (size_t by = begin; by < end; ++by) {
            uint8_t* row = blocks.bytes.data() + by * size_t(wide) * blockBytes;
            if (colour) { // bc1 / bc3 fit groups of blocks at once
                ColourLanes lanes;
                for (int bx = 0; bx < wide; bx += kBc1Bc3GroupBlocks) {
                    const int count = std::min(kBc1Bc3GroupBlocks, wide - bx);
                    gatherColourLanes(image, bx, int(by), count, lanes);
                    (format == BlockFormat::kBc1 ? encodeBc1Lanes : encodeBc3Lanes)(
                        lanes, count, row + size_t(bx) * blockBytes);
                }
                continue;
            }
            if (normals) { // so do bc5 normals
                Bc5Lanes lanes;
                for (int bx = 0; bx < wide; bx += kBc5GroupBlocks) {
                    const int count = std::min(kBc5GroupBlocks, wide - bx);
                    gatherNormalLanes(image, bx, int(by), count, lanes);
                    encodeBc5NormalLanes(lanes, count, row + size_t(bx) * blockBytes);
                }
                continue;
            }
            for (int bx = 0; bx < wide; ++bx)
                encodeOne(image, format, content, quality, bx, int(by),
                          row + size_t(bx) * blockBytes);
        }
    });
    return blocks;
}

} // namespace

BlockImage encodeBlocks(const Image& image, BlockFormat format, BlockContent content,
                        Bc7Quality quality) {
    if (isAstc(format)) return encodeAstcBlocks(image, format, content, false);
    return encodeAll(image, format, content, quality);
}

BlockImage encodeBlocks(const CodeImage8& codes, BlockFormat format, BlockContent content,
                        Bc7Quality quality) {
    if (isAstc(format)) return encodeAstcBlocks(codes, format, content, false);
    return encodeAll(codes, format, content, quality);
}

Result<Image> decodeBlocks(const BlockImage& blocks, const std::string& path) {
    const BlockFormatInfo& info = blockFormatInfo(blocks.format);
    if (blocks.width <= 0 || blocks.height <= 0)
        return inputError(path, "block image has no texels");
    if (blocks.bytes.size() != blockLevelBytes(blocks.format, blocks.width, blocks.height))
        return inputError(
            path, std::string(info.name) + " level of " + std::to_string(blocks.width) + " x " +
                      std::to_string(blocks.height) + " needs " +
                      std::to_string(blockLevelBytes(blocks.format, blocks.width, blocks.height)) +
                      " bytes, has " + std::to_string(blocks.bytes.size()));
    if (isAstc(blocks.format)) return decodeAstcBlocks(blocks, false, path);
    Image image(blocks.width, blocks.height, info.channels);
    const int wide = blocks.blocksWide();
    const size_t blockBytes = size_t(info.bytesPerBlock);
    parallelFor(size_t(blocks.blocksHigh()), 8, [&](size_t begin, size_t end) {
        for (size_t by = begin; by < end; ++by)
            for (int bx = 0; bx < wide; ++bx) {
                const uint8_t* block =
                    blocks.bytes.data() + (by * size_t(wide) + size_t(bx)) * blockBytes;
                float texels[64];
                if (blocks.format == BlockFormat::kBc4) {
                    decodeBc4Block(block, texels);
                } else if (blocks.format == BlockFormat::kBc5) {
                    float x[16], y[16];
                    decodeBc4Block(block, x);
                    decodeBc4Block(block + 8, y);
                    for (int i = 0; i < 16; ++i) texels[2 * i] = x[i], texels[2 * i + 1] = y[i];
                } else if (blocks.format == BlockFormat::kBc1) {
                    decodeBc1Block(block, texels);
                } else if (blocks.format == BlockFormat::kBc2) {
                    decodeBc2Block(block, texels);
                } else if (blocks.format == BlockFormat::kBc3) {
                    decodeBc3Block(block, texels);
                } else if (isHdrFormat(blocks.format)) {
                    decodeBc6hBlock(block, blocks.format == BlockFormat::kBc6hSigned, texels);
                } else {
                    decodeBc7Block(block, texels);
                }
                for (int ty = 0; ty < 4; ++ty)
                    for (int tx = 0; tx < 4; ++tx) {
                        const int x = bx * 4 + tx, y = int(by) * 4 + ty;
                        if (x >= blocks.width || y >= blocks.height) continue;
                        std::memcpy(image.pixel(x, y), texels + (ty * 4 + tx) * info.channels,
                                    sizeof(float) * size_t(info.channels));
                    }
            }
    });
    return image;
}

Image normalsFromBc5(const Image& decoded) {
    MESO_CHECK(decoded.channels() >= 2, "normalsFromBc5 takes two channels");
    Image normals(decoded.width(), decoded.height(), 3);
    const size_t count = decoded.pixelCount();
    const size_t c = size_t(decoded.channels());
    parallelFor(count, 1 << 14, [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            const float x = decoded.data()[i * c] * 2.0f - 1.0f;
            const float y = decoded.data()[i * c + 1] * 2.0f - 1.0f;
            const float z = std::sqrt(std::max(0.0f, 1.0f - x * x - y * y));
            const float length = std::sqrt(x * x + y * y + z * z);
            float* n = normals.data() + 3 * i;
            n[0] = x / length, n[1] = y / length, n[2] = z / length;
        }
    });
    return normals;
}

Image rgbCodesFromBc5(const Image& decoded) {
    Image codes = normalsFromBc5(decoded);
    for (float& v : codes.values()) v = v * 0.5f + 0.5f;
    return codes;
}

Result<BlockImage> flippedVertically(const BlockImage& blocks, const std::string& path) {
    const int h = blocks.height;
    if (isAstc(blocks.format))
        return inputError(path, std::string(blockFormatInfo(blocks.format).name) +
                                    " blocks cannot be mirrored exactly (their partitions are "
                                    "hashed, not symmetric)");
    if (h > 4 && h % 4 != 0)
        return inputError(path, "a level of height " + std::to_string(h) +
                                    " (over 4, not a multiple of 4) cannot be flipped block by "
                                    "block");
    int rowOf[4] = {3, 2, 1, 0};
    if (h < 4)
        for (int r = 0; r < 4; ++r) rowOf[r] = r < h ? h - 1 - r : r;
    BlockImage flipped = blocks;
    const size_t blockBytes = size_t(blockFormatInfo(blocks.format).bytesPerBlock);
    const size_t rowBytes = size_t(blocks.blocksWide()) * blockBytes;
    const int high = blocks.blocksHigh();
    if (isHdrFormat(blocks.format))
        return inputError(path, "bc6h blocks cannot be flipped block by block (their partitions "
                                "and anchor texels do not flip)");
    for (int by = 0; by < high; ++by) {
        uint8_t* row = flipped.bytes.data() + size_t(high - 1 - by) * rowBytes;
        std::memcpy(row, blocks.bytes.data() + size_t(by) * rowBytes, rowBytes);
        for (size_t b = 0; b < rowBytes; b += blockBytes) {
            uint8_t* block = row + b;
            if (blocks.format == BlockFormat::kBc4) {
                permuteBc4Rows(block, rowOf);
            } else if (blocks.format == BlockFormat::kBc5) {
                permuteBc4Rows(block, rowOf);
                permuteBc4Rows(block + 8, rowOf);
            } else if (blocks.format == BlockFormat::kBc1) {
                permuteBc1Rows(block, rowOf);
            } else if (blocks.format == BlockFormat::kBc2) {
                permuteBc2AlphaRows(block, rowOf);
                permuteBc1Rows(block + 8, rowOf);
            } else if (blocks.format == BlockFormat::kBc3) {
                permuteBc4Rows(block, rowOf);
                permuteBc1Rows(block + 8, rowOf);
            } else if (!permuteBc7Rows(block, rowOf, std::min(h, 4))) {
                return inputError(
                    path,
                    "bc7 block of mode " + std::to_string(bc7BlockMode(block)) + ", partition " +
                        std::to_string(bc7::unpack(block).partition) +
                        " cannot be flipped exactly (no partition of its mode holds the flipped "
                        "pattern)",
                    "block " +
                        std::to_string(size_t(by) * size_t(blocks.blocksWide()) + b / blockBytes));
            }
        }
    }
    return flipped;
}

} // namespace meso
