// BC1, BC3 and BC6H in DDS and KTX2: the format numbers meso writes, the round trip, and the
// decoders against OpenImageIO's.
#include <meso/io/texture/block_texture.h>

#include <meso/io/image/image_io.h>
#include <meso/io/image/oiio_backend.h>
#include <meso/maps/bc6h_layout.h>

#include "support/test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

namespace meso {

namespace fs = std::filesystem;

namespace {

fs::path scratch() {
    static const test::ScratchDir dir("block-texture-colour-hdr");
    return dir.path();
}

std::string at(const std::string& name) { return (scratch() / name).string(); }

bool haveTool(const char* tool) {
    return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

uint32_t u32At(const std::string& path, size_t offset) {
    std::ifstream in(path, std::ios::binary);
    in.seekg(std::streamoff(offset));
    uint8_t b[4] = {};
    in.read(reinterpret_cast<char*>(b), 4);
    return uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
}

Image rgba(int w, int h) {
    Image image(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = image.pixel(x, y);
            p[0] = float(x) / float(w), p[1] = float(y) / float(h);
            p[2] = 0.5f + 0.4f * std::sin(float(x + y) * 0.3f);
            p[3] = (x / 4 + y / 4) % 2 ? 1.0f : 0.25f;
        }
    return image;
}

Image hdr(int w, int h) {
    Image image(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c)
                image.at(x, y, c) = float(std::pow(10.0, -1.0 + 3.0 * x / w) * (1 + c + y % 3));
    return image;
}

} // namespace

// DXGI formats at byte 128 (the DX10 header; linear BC1 and BC3 have the legacy FourCC at 84
// instead), Vulkan formats at byte 12; sRGB colour gets the _SRGB variants as bc7 does; the file
// reads back to the blocks encodeBlocks gives.
TEST(BlockContainerColourHdr, FormatNumbersAndRoundTrip) {
    const struct {
        BlockFormat format;
        bool srgb;
        uint32_t dxgi, vk;
    } cases[] = {
        {BlockFormat::kBc1, false, 0x31545844, 133}, // "DXT1"
        {BlockFormat::kBc1, true, 72, 134},
        {BlockFormat::kBc3, false, 0x35545844, 137}, // "DXT5"
        {BlockFormat::kBc3, true, 78, 138},
        {BlockFormat::kBc6h, false, 95, 143},
        {BlockFormat::kBc6hSigned, false, 96, 144},
    };
    for (const auto& c : cases) {
        const std::string name = std::string(blockFormatInfo(c.format).name) + (c.srgb ? "s" : "");
        SCOPED_TRACE(name);
        const Image source = isHdrFormat(c.format) ? hdr(24, 16) : rgba(24, 16);
        ImageWriteOptions options;
        options.blockFormat = c.format;
        options.space = c.srgb ? ColorSpace::kSrgb : ColorSpace::kLinear;
        for (const char* ext : {".dds", ".ktx2"}) {
            const std::string path = at(name + ext);
            ASSERT_TRUE(writeImage(path, source, options));
            const bool dds = std::string(ext) == ".dds", fourCc = c.dxgi > 0xFFFF;
            EXPECT_EQ(u32At(path, dds ? (fourCc ? 84 : 128) : 12), dds ? c.dxgi : c.vk);
            const Result<BlockTexture> texture = readBlockTexture(path);
            ASSERT_TRUE(texture) << texture.error().message();
            EXPECT_EQ(texture->format, c.format);
            EXPECT_EQ(texture->srgb, c.srgb);
            const Image encoded = c.srgb ? srgbEncoded(source) : source;
            EXPECT_EQ(texture->levels[0], encodeBlocks(encoded, c.format));
            const Result<LoadedImage> loaded = readImage(path);
            ASSERT_TRUE(loaded);
            EXPECT_EQ(loaded->info.blockFormat, blockFormatInfo(c.format).name);
            EXPECT_EQ(loaded->info.isFloat, isHdrFormat(c.format));
            EXPECT_EQ(loaded->image.channels(), blockFormatInfo(c.format).channels);
        }
    }
}

// Random blocks of all fourteen modes in both formats, decoded by meso and by OpenImageIO
// (oiiotool to half-float EXR): every texel's bits agree. bench_bc6h_reference runs a million.
TEST(BlockContainerColourHdr, Bc6hDecodesBitExactlyAsOpenImageIo) {
    if (!haveTool("oiiotool")) GTEST_SKIP() << "oiiotool not installed";
    std::mt19937_64 random(5);
    for (const BlockFormat format : {BlockFormat::kBc6h, BlockFormat::kBc6hSigned}) {
        SCOPED_TRACE(blockFormatInfo(format).name);
        BlockImage level;
        level.format = format;
        level.width = 4 * 56, level.height = 4 * 32; // 1792 blocks: 128 of each mode
        level.bytes.resize(blockLevelBytes(format, level.width, level.height));
        for (size_t b = 0; b * 16 < level.bytes.size(); ++b) {
            uint8_t* block = level.bytes.data() + 16 * b;
            for (int i = 0; i < 16; i += 8) {
                const uint64_t bits = random();
                std::memcpy(block + i, &bits, 8);
            }
            const Bc6hMode& m = bc6hMode(int(b % 14) + 1);
            block[0] = uint8_t((block[0] & ~((1 << m.modeBitCount) - 1)) | m.modeBits);
        }
        BlockTexture texture;
        texture.format = format;
        texture.levels = {level};
        const std::string dds = at(std::string("random_") + blockFormatInfo(format).name + ".dds");
        ASSERT_TRUE(writeBlockTexture(dds, dds, texture));
        const std::string command =
            "oiiotool '" + dds + "' -d half -o '" + dds + ".exr' >/dev/null 2>&1";
        ASSERT_EQ(std::system(command.c_str()), 0);
        const Result<LoadedImage> reference = readImageThroughOiio(dds + ".exr");
        ASSERT_TRUE(reference) << reference.error().message();
        const Image meso = *decodeBlocks(level);
        ASSERT_EQ(reference->image.channels(), 3);
        ASSERT_EQ(reference->image.values().size(), meso.values().size());
        size_t differing = 0;
        for (size_t i = 0; i < meso.values().size(); ++i)
            differing += std::memcmp(&meso.values()[i], &reference->image.values()[i], 4) != 0;
        EXPECT_EQ(differing, 0u);
    }
}

// meso's BC1 (with cut-out alpha) and BC3 files as OpenImageIO decodes them: within the one
// code that rounding the palette's thirds to 8 bits moves.
TEST(BlockContainerColourHdr, OpenImageIoReadsMesoBc1AndBc3) {
    if (!haveTool("oiiotool")) GTEST_SKIP() << "oiiotool not installed";
    for (const BlockFormat format : {BlockFormat::kBc1, BlockFormat::kBc3}) {
        const std::string path = at(std::string("oiio_") + blockFormatInfo(format).name + ".dds");
        ImageWriteOptions options;
        options.blockFormat = format;
        ASSERT_TRUE(writeImage(path, rgba(32, 16), options));
        const std::string tif = path + ".tif";
        ASSERT_EQ(
            std::system(
                ("oiiotool '" + path + "' -d float -o '" + tif + "' >/dev/null 2>&1").c_str()),
            0);
        const Image theirs = readImage(tif)->image, ours = readImage(path)->image;
        ASSERT_EQ(theirs.channels(), 4);
        float worst = 0;
        for (size_t i = 0; i < ours.values().size(); ++i)
            worst = std::max(worst, std::abs(theirs.values()[i] - ours.values()[i]));
        EXPECT_LE(worst, 1.0f / 255 + 1e-6f) << blockFormatInfo(format).name;
    }
}

} // namespace meso
