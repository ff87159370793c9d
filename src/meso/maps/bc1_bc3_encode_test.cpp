#include <meso/maps/block_compression.h>

#include <meso/core/parallel.h>
#include <meso_support/maps/texture_bench.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <random>
#include <vector>

namespace meso {

namespace {

// Smooth colour with edges: three channels varying apart, and a hard diagonal step; alpha
// varies smoothly (opaque unless `alpha`).
Image colourField(int w, int h, bool alpha = false) {
    Image image(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = image.pixel(x, y);
            const bool step = x + y > w / 2 + (y % 7);
            p[0] = 0.5f + 0.45f * std::sin(x * 0.11f + y * 0.05f);
            p[1] = step ? 0.2f + 0.3f * std::cos(y * 0.13f) : 0.8f;
            p[2] = float(x) / float(w);
            p[3] = alpha ? 0.5f + 0.5f * std::sin(x * 0.2f) * std::cos(y * 0.3f) : 1.0f;
        }
    return image;
}

Image decoded(const BlockImage& blocks) { return *decodeBlocks(blocks); }

// The same image with its colour quantized to the nearest RGB565 per texel: the best any
// encoder of two 565 endpoints could do if every texel had its own pair.
double rgb565Psnr(const Image& image) {
    Image q = image;
    for (size_t i = 0; i < q.pixelCount(); ++i)
        for (int c = 0; c < 3; ++c) {
            float& v = q.data()[4 * i + size_t(c)];
            const int top = c == 1 ? 63 : 31;
            const int code = int(std::lround(v * float(top)));
            v = float(code) / float(top);
        }
    return psnr(image, q, 0, 3);
}

// Squared RGB error of one decoded block against its texels, in 8-bit code units.
double blockError(const float rgba[64], const float decoded[64]) {
    double sum = 0;
    for (int i = 0; i < 16; ++i)
        for (int c = 0; c < 3; ++c) {
            const double d = 255.0 * (double(decoded[4 * i + c]) - rgba[4 * i + c]);
            sum += d * d;
        }
    return sum;
}

int expand(int v, int bits) { return bits == 5 ? (v << 3) | (v >> 2) : (v << 2) | (v >> 4); }

// The range fit meso's encoder used before its ordering fit (and most fast encoders use): the
// texels' extent along their principal axis as endpoints, rounded to 565, then three rounds of
// nearest entries and least-squares refits; four colours. Returns the squared error.
double rangeFitError(const float rgba[64]) {
    double x[16][3], mean[3] = {};
    for (int i = 0; i < 16; ++i)
        for (int c = 0; c < 3; ++c) x[i][c] = 255.0 * rgba[4 * i + c], mean[c] += x[i][c] / 16;
    double m[3][3] = {};
    for (int i = 0; i < 16; ++i)
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) m[a][b] += (x[i][a] - mean[a]) * (x[i][b] - mean[b]);
    double axis[3] = {1, 1, 1};
    for (int iteration = 0; iteration < 16; ++iteration) {
        double w[3] = {}, length = 0;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) w[a] += m[a][b] * axis[b];
        for (double v : w) length += v * v;
        if (length < 1e-12) break;
        for (int a = 0; a < 3; ++a) axis[a] = w[a] / std::sqrt(length);
    }
    double lo = 1e30, hi = -1e30;
    for (auto& texel : x) {
        double p = 0;
        for (int c = 0; c < 3; ++c) p += (texel[c] - mean[c]) * axis[c];
        lo = std::min(lo, p), hi = std::max(hi, p);
    }
    double e0[3], e1[3];
    for (int c = 0; c < 3; ++c) e0[c] = mean[c] + hi * axis[c], e1[c] = mean[c] + lo * axis[c];
    double best = 1e30;
    for (int round = 0; round < 3; ++round) {
        double p0[3], p1[3];
        for (int c = 0; c < 3; ++c) {
            const int bits = c == 1 ? 6 : 5, top = (1 << bits) - 1;
            const auto nearest = [&](double v) {
                int q = std::clamp(int(std::lround(v * top / 255)), 0, top);
                for (int n = std::max(q - 1, 0); n <= std::min(q + 1, top); ++n)
                    if (std::abs(expand(n, bits) - v) < std::abs(expand(q, bits) - v)) q = n;
                return double(expand(q, bits));
            };
            p0[c] = nearest(e0[c]), p1[c] = nearest(e1[c]);
        }
        double error = 0, aa = 0, ab = 0, bb = 0, ax[3] = {}, bx[3] = {};
        for (auto& texel : x) {
            double bestTexel = 1e30, weight = 0;
            for (int s = 0; s <= 3; ++s) {
                const double w = s / 3.0;
                double e = 0;
                for (int c = 0; c < 3; ++c) {
                    const double d = texel[c] - (w * p0[c] + (1 - w) * p1[c]);
                    e += d * d;
                }
                if (e < bestTexel) bestTexel = e, weight = w;
            }
            error += bestTexel;
            aa += weight * weight, ab += weight * (1 - weight), bb += (1 - weight) * (1 - weight);
            for (int c = 0; c < 3; ++c)
                ax[c] += weight * texel[c], bx[c] += (1 - weight) * texel[c];
        }
        best = std::min(best, error);
        const double det = aa * bb - ab * ab;
        if (std::abs(det) < 1e-9) break;
        for (int c = 0; c < 3; ++c)
            e0[c] = (bb * ax[c] - ab * bx[c]) / det, e1[c] = (aa * bx[c] - ab * ax[c]) / det;
    }
    return best;
}

// Random blocks of several kinds: uniform colours, grey noise about a level, two noisy
// clusters, a noisy gradient.
std::vector<std::array<float, 64>> randomBlocks(int count, uint32_t seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::normal_distribution<float> noise(0.0f, 1.0f);
    std::vector<std::array<float, 64>> blocks{size_t(count)};
    for (int b = 0; b < count; ++b) {
        const int kind = b % 4;
        const float level = unit(random), spread = 0.02f + 0.1f * unit(random);
        float colourA[3], colourB[3];
        for (int c = 0; c < 3; ++c) colourA[c] = unit(random), colourB[c] = unit(random);
        for (int i = 0; i < 16; ++i) {
            float* p = blocks[size_t(b)].data() + 4 * i;
            const float n = spread * noise(random);
            for (int c = 0; c < 3; ++c) {
                float v = kind == 0   ? unit(random)
                          : kind == 1 ? level + n
                          : kind == 2
                              ? (i % 3 == 0 ? colourA[c] : colourB[c]) + spread * noise(random)
                              : colourA[c] + (colourB[c] - colourA[c]) * float(i) / 15 +
                                    0.3f * spread * noise(random);
                // 8-bit codes, as files hold them.
                p[c] = std::round(std::clamp(v, 0.0f, 1.0f) * 255) / 255;
            }
            p[3] = 1.0f;
        }
    }
    return blocks;
}

} // namespace

// The ordering fit (four colours, as BC3 writes them) against the range fit, on 4,000 random
// blocks of four kinds: lower total error on each kind (measured: 0.991, 0.883, 0.974 and 0.929
// of the range fit's for uniform random colours, grey noise, two clusters and a gradient), and
// on the structured kinds rarely much above it block by block (measured: 5 of 3,000 blocks more
// than 10% above, all grey noise that barely spreads, where the refits of the range fit land on
// other 565 codes; at most 31%). BC1, which tries three colours as well, is never above BC3.
TEST(Bc1Bc3Encode, OrderingFitBeatsTheRangeFit) {
    const auto blocks = randomBlocks(4000, 7);
    double ours[4] = {}, range[4] = {}, worst = 0;
    int above = 0;
    for (size_t b = 0; b < blocks.size(); ++b) {
        const float* block = blocks[b].data();
        uint8_t bc1[8], bc3[16];
        float decoded[64];
        encodeBc3Block(block, bc3);
        decodeBc3Block(bc3, decoded);
        const double four = blockError(block, decoded), reference = rangeFitError(block);
        encodeBc1Block(block, bc1);
        decodeBc1Block(bc1, decoded);
        ASSERT_LE(blockError(block, decoded), four + 1e-3) << "block " << b;
        const int kind = int(b % 4);
        ours[kind] += four, range[kind] += reference;
        if (kind == 0) continue;
        const double excess = (four - reference) / std::max(reference, 1.0);
        worst = std::max(worst, excess);
        above += excess > 0.1;
    }
    EXPECT_LT(ours[0], 0.995 * range[0]);
    EXPECT_LT(ours[1], 0.9 * range[1]);
    EXPECT_LT(ours[2], 0.98 * range[2]);
    EXPECT_LT(ours[3], 0.94 * range[3]);
    EXPECT_LE(above, 5);
    EXPECT_LT(worst, 0.35);
}

// Blocks a BC1 / BC3 block can hold exactly (random 565 endpoints, random indices, decoded) come
// back exactly: the ordering fit finds their runs and the quantization their codes.
TEST(Bc1Bc3Encode, ExactlyRepresentableBlocksComeBackExactly) {
    std::mt19937 random(11);
    int four = 0, three = 0;
    for (int n = 0; n < 2000; ++n) {
        uint8_t source[8];
        for (uint8_t& byte : source) byte = uint8_t(random());
        const int c0 = source[0] | source[1] << 8, c1 = source[2] | source[3] << 8;
        if (c0 <= c1) { // three colours: keep index 3 (transparent black) out
            for (int b = 4; b < 8; ++b)
                for (int i = 0; i < 4; ++i)
                    if (((source[b] >> (2 * i)) & 3) == 3) source[b] &= uint8_t(~(1 << (2 * i)));
        }
        float texels[64], decoded[64];
        decodeBc1Block(source, texels);
        uint8_t bc1[8];
        encodeBc1Block(texels, bc1);
        decodeBc1Block(bc1, decoded);
        for (int i = 0; i < 64; ++i) ASSERT_EQ(decoded[i], texels[i]) << "bc1 block " << n;
        (c0 > c1 ? four : three)++;
        if (c0 > c1) { // BC3 decodes four colours: the same colours come back from it too
            uint8_t bc3[16];
            encodeBc3Block(texels, bc3);
            decodeBc3Block(bc3, decoded);
            for (int i = 0; i < 16; ++i)
                for (int c = 0; c < 3; ++c)
                    ASSERT_EQ(decoded[4 * i + c], texels[4 * i + c]) << "bc3 block " << n;
        }
    }
    EXPECT_GT(four, 900);
    EXPECT_GT(three, 900);
}

// Sixteen blocks share the encoder's lanes: each block's bytes are those it gets alone.
TEST(Bc1Bc3Encode, BlocksInAGroupEncodeAsAlone) {
    const auto blocks = randomBlocks(37, 3);
    ColourLanes lanes;
    for (int b = 0; b < kBc1Bc3GroupBlocks; ++b)
        for (int t = 0; t < 16; ++t)
            for (int c = 0; c < 4; ++c) lanes.rgba[c][t][b] = blocks[size_t(b)][size_t(4 * t + c)];
    // Cut out a few texels of two blocks, so that lanes differ in mode.
    lanes.rgba[3][5][2] = lanes.rgba[3][6][9] = 0.25f;
    uint8_t group1[8 * kBc1Bc3GroupBlocks], group3[16 * kBc1Bc3GroupBlocks];
    encodeBc1Lanes(lanes, kBc1Bc3GroupBlocks, group1);
    encodeBc3Lanes(lanes, kBc1Bc3GroupBlocks, group3);
    for (int b = 0; b < kBc1Bc3GroupBlocks; ++b) {
        float rgba[64];
        for (int t = 0; t < 16; ++t)
            for (int c = 0; c < 4; ++c) rgba[4 * t + c] = lanes.rgba[c][t][b];
        uint8_t alone1[8], alone3[16];
        encodeBc1Block(rgba, alone1);
        encodeBc3Block(rgba, alone3);
        EXPECT_TRUE(std::equal(alone1, alone1 + 8, group1 + 8 * b)) << "bc1 block " << b;
        EXPECT_TRUE(std::equal(alone3, alone3 + 16, group3 + 16 * b)) << "bc3 block " << b;
    }
}

TEST(Bc1Bc3Encode, Bc1ColourKeepsOver31Db) {
    const Image colour = colourField(64, 48);
    const BlockImage blocks = encodeBlocks(colour, BlockFormat::kBc1);
    EXPECT_EQ(blocks.bytes.size(), 8u * 16u * 12u);
    // Four entries on one line per block, 565 endpoints, and many blocks cut by the step:
    // 31.76 dB measured on this field (the range fit before the ordering fit: 31.7 dB; per-texel
    // 565 rounding alone: 41.7 dB; nvcompress 2.0.8 -bc1 on the same field's 8-bit codes: 21.3 dB).
    const Image out = decoded(blocks);
    EXPECT_GT(psnr(colour, out, 0, 3), 31.0);
    EXPECT_LT(psnr(colour, out, 0, 3), rgb565Psnr(colour));
}

TEST(Bc1Bc3Encode, Bc1OneBitAlphaIsKeptExactly) {
    Image image = colourField(32, 32);
    int cut = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            float& a = image.at(x, y, 3);
            a = ((x / 3 + y / 5) % 3 == 0) ? 0.3f : 0.7f; // below and above the 0.5 cut
            cut += a < 0.5f;
        }
    ASSERT_GT(cut, 100);
    const Image out = decoded(encodeBlocks(image, BlockFormat::kBc1));
    double opaqueError = 0;
    int opaque = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            const bool kept = image.at(x, y, 3) >= 0.5f;
            ASSERT_EQ(out.at(x, y, 3), kept ? 1.0f : 0.0f) << x << ", " << y;
            if (!kept) {
                for (int c = 0; c < 3; ++c) ASSERT_EQ(out.at(x, y, c), 0.0f); // transparent black
                continue;
            }
            for (int c = 0; c < 3; ++c) {
                const double d = out.at(x, y, c) - image.at(x, y, c);
                opaqueError += d * d;
            }
            ++opaque;
        }
    // The opaque texels share three entries per block: 29.88 dB measured (range fit: 29.8 dB).
    EXPECT_GT(10 * std::log10(1.0 / (opaqueError / (3.0 * opaque))), 29.0);
}

TEST(Bc1Bc3Encode, Bc1FullyTransparentAndOpaqueBlocks) {
    Image image(8, 4, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) {
            float* p = image.pixel(x, y);
            p[0] = 0.9f, p[1] = 0.1f, p[2] = 0.4f;
            p[3] = x < 4 ? 0.0f : 1.0f;
        }
    const BlockImage blocks = encodeBlocks(image, BlockFormat::kBc1);
    const Image out = decoded(blocks);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) {
            EXPECT_EQ(out.at(x, y, 3), x < 4 ? 0.0f : 1.0f);
            if (x < 4) continue;
            // One colour: the nearest palette entry, within 565 precision.
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(out.at(x, y, c), image.at(x, y, c), 1.5f / 255) << c;
        }
}

// A flat colour lands on the palette entry nearest it: BC1 and BC3 both within 1.5 codes per
// channel for every grey level (565 endpoints alone are up to 4 codes off).
TEST(Bc1Bc3Encode, SingleColourBlocksUseTheNearestEntry) {
    for (int level = 0; level < 256; level += 5) {
        Image flat(4, 4, 4);
        for (size_t i = 0; i < flat.pixelCount(); ++i) {
            float* p = flat.data() + 4 * i;
            p[0] = float(level) / 255, p[1] = float(255 - level) / 255;
            p[2] = float((level * 7) % 256) / 255, p[3] = 1.0f;
        }
        for (BlockFormat format : {BlockFormat::kBc1, BlockFormat::kBc3}) {
            const Image out = decoded(encodeBlocks(flat, format));
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(out.at(1, 2, c), flat.at(1, 2, c), 1.5f / 255)
                    << blockFormatInfo(format).name << " level " << level << " channel " << c;
        }
    }
}

TEST(Bc1Bc3Encode, Bc3KeepsAlphaAsBc4AndColourAsBc1) {
    const Image colour = colourField(64, 48, true);
    const BlockImage blocks = encodeBlocks(colour, BlockFormat::kBc3);
    EXPECT_EQ(blocks.bytes.size(), 16u * 16u * 12u);
    const Image out = decoded(blocks);
    EXPECT_GT(psnr(colour, out, 0, 3), 31.0); // the colour as bc1's: 31.76 dB
    EXPECT_GT(psnr(colour, out, 3, 1), 39.0); // eight levels of a fast sin · cos: 39.8 dB
    // The colour half is a four-colour block: c0 > c1 or one colour.
    for (size_t b = 0; b < blocks.bytes.size(); b += 16) {
        const int c0 = blocks.bytes[b + 8] | blocks.bytes[b + 9] << 8;
        const int c1 = blocks.bytes[b + 10] | blocks.bytes[b + 11] << 8;
        ASSERT_GE(c0, c1);
    }
}

TEST(Bc1Bc3Encode, SameBytesAtAnyThreadCountAndFromCodes) {
    const Image colour = colourField(70, 38);
    for (BlockFormat format : {BlockFormat::kBc1, BlockFormat::kBc3}) {
        BlockImage one;
        {
            ThreadLimit limit(1);
            one = encodeBlocks(colour, format);
        }
        EXPECT_EQ(one, encodeBlocks(colour, format)) << blockFormatInfo(format).name;
        CodeImage8 codes(70, 38, 4);
        for (size_t i = 0; i < codes.pixelCount() * 4; ++i)
            codes.data()[i] = uint8_t((i * 37 + (i / 211) * 11) % 256);
        EXPECT_EQ(encodeBlocks(codes, format), encodeBlocks(codes.toImage(), format));
    }
}

TEST(Bc1Bc3Encode, FlipIsExact) {
    Image image = colourField(8, 8);
    for (size_t i = 0; i < image.pixelCount(); i += 3) image.data()[4 * i + 3] = 0.0f;
    for (BlockFormat format : {BlockFormat::kBc1, BlockFormat::kBc3}) {
        const BlockImage blocks = encodeBlocks(image, format);
        const Image before = decoded(blocks), after = decoded(*flippedVertically(blocks));
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x)
                for (int c = 0; c < 4; ++c) ASSERT_EQ(after.at(x, y, c), before.at(x, 7 - y, c));
    }
}

} // namespace meso
