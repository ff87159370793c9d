#include <meso/maps/block_compression.h>

#include <meso/core/parallel.h>
#include <meso/maps/height_to_normal.h>
#include "support/test_fields.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace meso {

namespace {

double psnr(const Image& a, const Image& b, int channels) {
    double sum = 0;
    size_t count = 0;
    for (size_t i = 0; i < a.pixelCount(); ++i)
        for (int c = 0; c < channels; ++c) {
            const double d = double(a.data()[i * size_t(a.channels()) + size_t(c)]) -
                             b.data()[i * size_t(b.channels()) + size_t(c)];
            sum += d * d, ++count;
        }
    return 10 * std::log10(1.0 / std::max(sum / double(count), 1e-20));
}

double angleDegrees(const float* a, const float* b) {
    const double d = double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2];
    return std::acos(std::clamp(d, -1.0, 1.0)) * 180 / std::numbers::pi;
}

struct AngleStats {
    double mean = 0, max = 0;
};

AngleStats angularError(const Image& normals, const Image& decodedBc5) {
    const Image rebuilt = normalsFromBc5(decodedBc5);
    AngleStats s;
    for (size_t i = 0; i < normals.pixelCount(); ++i) {
        const double a = angleDegrees(normals.data() + 3 * i, rebuilt.data() + 3 * i);
        s.mean += a, s.max = std::max(s.max, a);
    }
    s.mean /= double(normals.pixelCount());
    return s;
}

// A bumpy tangent-space map: unit normals of sin·sin heights, strong enough to tilt 60°.
Image bumpyNormals(int size) {
    HeightToNormalSettings settings;
    settings.heightScaleTexels = 1.0;
    return heightToNormals(test::sampleHeight(test::sinSin(6.0, size, size, 3, 5), size, size, 1.0),
                           settings);
}

Image normalCodes(const Image& normals) {
    Image codes(normals.width(), normals.height(), 3);
    for (size_t i = 0; i < normals.values().size(); ++i)
        codes.values()[i] = normals.values()[i] * 0.5f + 0.5f;
    return codes;
}

Image colourField(int w, int h) {
    Image image(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = image.pixel(x, y);
            p[0] = 0.5f + 0.5f * std::sin(x * 0.11f + y * 0.05f);
            p[1] = 0.5f + 0.4f * std::cos(y * 0.13f);
            p[2] = float(x) / float(w);
            p[3] = 1.0f;
        }
    return image;
}

Image decoded(const BlockImage& blocks) { return *decodeBlocks(blocks); }

// x and y codes (in [0, 1], 8-bit steps) of 16 normals per block, of five kinds in turn: gentle
// slopes, steep ones near the rim (codes whose neighbours leave the unit disc), uniform noise,
// one flat code (fitted exactly) and slopes that reach codes 0 and 255 (the six-value mode).
std::vector<std::array<float, 32>> normalBlocks(int count) {
    uint32_t state = 12345;
    const auto next = [&] { return (state = state * 1664525u + 1013904223u) >> 8; };
    const auto uniform = [&] { return float(next() % 65536) / 65536.0f; };
    std::vector<std::array<float, 32>> blocks(static_cast<size_t>(count));
    for (int b = 0; b < count; ++b) {
        const int kind = b % 5;
        const float tilt = kind == 0 ? 0.5f : 0.97f, turn = 6.2831853f * uniform();
        for (int t = 0; t < 16; ++t) {
            const float jitter = kind == 3 ? 0.0f : 0.15f * (uniform() - 0.5f);
            float x = tilt * std::cos(turn + jitter), y = tilt * std::sin(turn + jitter);
            if (kind == 2) x = 2 * uniform() - 1, y = 2 * uniform() - 1;
            if (kind == 4) x = t < 4 ? -1.0f : t < 8 ? 1.0f : x, y = t == 9 ? 1.0f : y;
            blocks[size_t(b)][size_t(t)] = std::round((x * 0.5f + 0.5f) * 255) / 255;
            blocks[size_t(b)][size_t(16 + t)] = std::round((y * 0.5f + 0.5f) * 255) / 255;
        }
    }
    return blocks;
}

} // namespace

TEST(BlockCompression, Bc4SmoothHeightsKeepOver42Db) {
    Image height(64, 64, 1);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            height.at(x, y, 0) = 0.5f + 0.45f * std::sin(x * 0.2f) * std::cos(y * 0.15f);
    const BlockImage blocks = encodeBlocks(height, BlockFormat::kBc4);
    EXPECT_EQ(blocks.bytes.size(), 16u * 16u * 8u);
    EXPECT_GT(psnr(height, decoded(blocks), 1), 42.0); // 43.4 dB measured
}

TEST(BlockCompression, Bc4ConstantAndExtremeBlocksAreExact) {
    Image image(4, 8, 1);
    for (int x = 0; x < 4; ++x)
        for (int y = 0; y < 4; ++y) image.at(x, y, 0) = 100.0f / 255.0f;
    for (int x = 0; x < 4; ++x)
        for (int y = 4; y < 8; ++y) image.at(x, y, 0) = (x + y) % 2 ? 1.0f : 0.0f;
    const Image out = decoded(encodeBlocks(image, BlockFormat::kBc4));
    for (size_t i = 0; i < image.values().size(); ++i)
        EXPECT_NEAR(out.values()[i], image.values()[i], 1e-6f) << i;
}

TEST(BlockCompression, Bc5SteepNormalsStayNearOneDegreeAndAngularBeatsPerChannel) {
    const Image normals = bumpyNormals(128);
    const Image codes = normalCodes(normals);
    const AngleStats angular = angularError(
        normals, decoded(encodeBlocks(codes, BlockFormat::kBc5, BlockContent::kTangentNormal)));
    const AngleStats perChannel =
        angularError(normals, decoded(encodeBlocks(codes, BlockFormat::kBc5, BlockContent::kData)));
    EXPECT_LT(angular.mean, 1.4); // 1.20° measured on tilts up to 60°
    EXPECT_LT(angular.max, 6.0);
    EXPECT_LE(angular.mean, perChannel.mean);
}

// Sixteen normal blocks share the encoder's lanes: each block's bytes are those it gets alone,
// in full groups and in a last group of three.
TEST(BlockCompression, Bc5NormalBlocksInAGroupEncodeAsAlone) {
    const auto blocks = normalBlocks(40 * kBc5GroupBlocks + 3);
    int sixValues = 0, eightValues = 0;
    for (size_t first = 0; first < blocks.size(); first += kBc5GroupBlocks) {
        const int count = int(std::min(blocks.size() - first, size_t(kBc5GroupBlocks)));
        Bc5Lanes lanes;
        for (int b = 0; b < kBc5GroupBlocks; ++b)
            for (int t = 0; t < 16; ++t)
                for (int c = 0; c < 2; ++c)
                    lanes.xy[c][t][b] = blocks[first + size_t(std::min(b, count - 1))][16 * c + t];
        uint8_t group[16 * kBc5GroupBlocks];
        encodeBc5NormalLanes(lanes, count, group);
        for (int b = 0; b < count; ++b) {
            const float* block = blocks[first + size_t(b)].data();
            uint8_t alone[16];
            encodeBc5NormalBlock(block, block + 16, alone);
            EXPECT_TRUE(std::equal(alone, alone + 16, group + 16 * b)) << "block " << first + b;
            for (int c = 0; c < 2; ++c)
                (alone[8 * c] > alone[8 * c + 1] ? eightValues : sixValues)++;
        }
    }
    // Both modes occur, so both the lanes and the one-block path were compared.
    EXPECT_GT(sixValues, 50);
    EXPECT_GT(eightValues, 1000);
}

TEST(BlockCompression, Bc7ColourKeepsOver35Db) {
    const Image colour = colourField(64, 48);
    const BlockImage blocks = encodeBlocks(colour, BlockFormat::kBc7);
    EXPECT_EQ(blocks.bytes.size(), 16u * 12u * 16u);
    // Three channels varying independently: mode 6 alone (one line through RGBA) gives 36.3 dB.
    EXPECT_GT(psnr(colour, decoded(blocks), 4), 35.0);
}

TEST(BlockCompression, SizesNotMultiplesOfFourArePaddedAndKeepTheirSize) {
    const Image colour = colourField(5, 3);
    for (BlockFormat format : {BlockFormat::kBc4, BlockFormat::kBc7}) {
        const BlockImage blocks = encodeBlocks(colour, format);
        EXPECT_EQ(blocks.blocksWide(), 2);
        EXPECT_EQ(blocks.blocksHigh(), 1);
        const Image out = decoded(blocks);
        EXPECT_EQ(out.width(), 5);
        EXPECT_EQ(out.height(), 3);
        EXPECT_GT(psnr(colour, out, blockFormatInfo(format).channels), 38.0);
    }
}

TEST(BlockCompression, SameBytesAtAnyThreadCount) {
    const Image codes = normalCodes(bumpyNormals(96));
    BlockImage one, all;
    {
        ThreadLimit limit(1);
        one = encodeBlocks(codes, BlockFormat::kBc5, BlockContent::kTangentNormal);
    }
    all = encodeBlocks(codes, BlockFormat::kBc5, BlockContent::kTangentNormal);
    EXPECT_EQ(one, all);
}

TEST(BlockCompression, VerticalFlipIsExactForEveryFormat) {
    const Image colour = colourField(8, 8);
    for (BlockFormat format : {BlockFormat::kBc4, BlockFormat::kBc5, BlockFormat::kBc7})
        for (int height : {8, 2, 1}) {
            Image part(8, height, 4);
            for (int y = 0; y < height; ++y)
                for (int x = 0; x < 8; ++x)
                    for (int c = 0; c < 4; ++c) part.at(x, y, c) = colour.at(x, y, c);
            const BlockImage blocks = encodeBlocks(part, format);
            const Image before = decoded(blocks);
            const Image after = decoded(*flippedVertically(blocks));
            for (int y = 0; y < height; ++y)
                for (int x = 0; x < 8; ++x)
                    for (int c = 0; c < before.channels(); ++c)
                        ASSERT_EQ(after.at(x, y, c), before.at(x, height - 1 - y, c))
                            << blockFormatInfo(format).name << " height " << height;
        }
}

TEST(BlockCompression, FlipRefusesHeightsThatSplitBlocks) {
    const BlockImage blocks = encodeBlocks(colourField(8, 6), BlockFormat::kBc4);
    const Result<BlockImage> flipped = flippedVertically(blocks, "x.ktx2");
    ASSERT_FALSE(flipped);
    EXPECT_NE(flipped.error().message().find("height 6"), std::string::npos);
}

TEST(BlockCompression, Bc7LevelsOfEveryModeDecodeAsTheirBlocks) {
    BlockImage blocks;
    blocks.format = BlockFormat::kBc7;
    blocks.width = 4 * 16, blocks.height = 4 * 9; // 144 blocks: every mode, reserved ones too
    blocks.bytes.resize(blocks.blocksWide() * blocks.blocksHigh() * 16u);
    for (size_t b = 0; b < blocks.bytes.size(); b += 16)
        for (int k = 0; k < 16; ++k)
            blocks.bytes[b + size_t(k)] = uint8_t((b * 7 + size_t(k) * 29) % 251);
    for (size_t b = 0; b < blocks.bytes.size(); b += 16 * 13) blocks.bytes[b] = 0;
    const Result<Image> out = decodeBlocks(blocks, "every.dds");
    ASSERT_TRUE(out);
    for (int by = 0; by < blocks.blocksHigh(); ++by)
        for (int bx = 0; bx < blocks.blocksWide(); ++bx) {
            float rgba[64];
            decodeBc7Block(&blocks.bytes[size_t(by * blocks.blocksWide() + bx) * 16], rgba);
            for (int t = 0; t < 16; ++t)
                for (int c = 0; c < 4; ++c)
                    ASSERT_EQ(out->at(bx * 4 + t % 4, by * 4 + t / 4, c), rgba[4 * t + c]);
        }
}

TEST(BlockCompression, TruncatedLevelIsAnInputError) {
    BlockImage blocks = encodeBlocks(colourField(8, 8), BlockFormat::kBc4);
    blocks.bytes.pop_back();
    EXPECT_FALSE(decodeBlocks(blocks, "t.ktx2"));
}

// 8-bit codes encode to the bytes of the float image of the same codes, in every format and
// content kind, with edge blocks padded (70 × 38 texels).
TEST(BlockCompression, CodesEncodeAsTheirFloatImage) {
    for (int channels : {1, 2, 3, 4}) {
        CodeImage8 codes(70, 38, channels);
        for (size_t i = 0; i < codes.pixelCount() * size_t(channels); ++i)
            codes.data()[i] = uint8_t((i * 37 + (i / 211) * 11) % 256);
        const Image image = codes.toImage();
        for (BlockFormat format : {BlockFormat::kBc4, BlockFormat::kBc5, BlockFormat::kBc7})
            for (BlockContent content : {BlockContent::kData, BlockContent::kTangentNormal}) {
                if (content == BlockContent::kTangentNormal && format != BlockFormat::kBc5)
                    continue;
                EXPECT_EQ(encodeBlocks(codes, format, content),
                          encodeBlocks(image, format, content))
                    << blockFormatInfo(format).name << " with " << channels << " channels";
            }
    }
}

} // namespace meso
