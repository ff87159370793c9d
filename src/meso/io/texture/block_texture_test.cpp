#include <meso/io/texture/block_texture.h>

#include <meso/io/image/image_io.h>
#include <meso/io/texture/mip_chain_io.h>

#include "support/test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace meso {

namespace fs = std::filesystem;

namespace {

fs::path scratch() {
    static const test::ScratchDir dir("block-texture");
    return dir.path();
}

std::string at(const std::string& name) { return (scratch() / name).string(); }

// rgb codes of a tilted-wave tangent-space normal map.
Image normalCodes(int w, int h) {
    Image codes(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float nx = 0.5f * std::sin(x * 0.3f), ny = 0.4f * std::cos(y * 0.2f);
            const float nz = std::sqrt(1 - nx * nx - ny * ny);
            float* p = codes.pixel(x, y);
            p[0] = nx * 0.5f + 0.5f, p[1] = ny * 0.5f + 0.5f, p[2] = nz * 0.5f + 0.5f;
        }
    return codes;
}

Image colour(int w, int h) {
    Image image(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = image.pixel(x, y);
            p[0] = float(x) / float(w), p[1] = float(y) / float(h), p[2] = 0.9f;
        }
    return image;
}

std::vector<uint8_t> fileBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const std::string& path, const std::vector<uint8_t>& bytes) {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

ImageWriteOptions normalOptions(BlockFormat format) {
    ImageWriteOptions options;
    options.blockFormat = format;
    options.metadata = {{"encoding", "rgb8"}, {"green", "dx"}};
    return options;
}

} // namespace

class BlockContainer : public testing::TestWithParam<const char*> {};

TEST_P(BlockContainer, Bc5RoundTripGivesTheDecoderValuesAndMetadata) {
    const std::string path = at(std::string("n") + GetParam());
    const Image codes = normalCodes(20, 12);
    ASSERT_TRUE(writeImage(path, codes, normalOptions(BlockFormat::kBc5)));
    const Result<LoadedImage> loaded = readImage(path);
    ASSERT_TRUE(loaded) << loaded.error().message();
    EXPECT_EQ(loaded->info.blockFormat, "bc5");
    EXPECT_EQ(loaded->info.mipLevels, 1);
    EXPECT_EQ(loaded->info.metadata.at("green"), "dx");
    const BlockImage blocks = encodeBlocks(codes, BlockFormat::kBc5, BlockContent::kTangentNormal);
    EXPECT_EQ(readBlockTexture(path)->levels[0], blocks);
    EXPECT_EQ(loaded->image, rgbCodesFromBc5(*decodeBlocks(blocks)));
}

TEST_P(BlockContainer, MipChainHoldsEveryLevel) {
    const std::string path = at(std::string("chain") + GetParam());
    MipChainOutput chain{path, {}, {}};
    for (int w = 16, h = 8; w >= 1; w /= 2, h = std::max(1, h / 2))
        chain.levels.push_back(colour(w, h));
    chain.options.blockFormat = BlockFormat::kBc7;
    ASSERT_TRUE(writeMipChains({&chain, 1}));
    const Result<std::vector<Image>> levels = readMipLevels(path);
    ASSERT_TRUE(levels) << levels.error().message();
    ASSERT_EQ(levels->size(), 5u);
    for (size_t l = 0; l < 5; ++l) {
        EXPECT_EQ((*levels)[l].width(), chain.levels[l].width());
        EXPECT_EQ((*levels)[l], *decodeBlocks(encodeBlocks(chain.levels[l], BlockFormat::kBc7)));
    }
    EXPECT_EQ(readImage(path)->info.mipLevels, 5);
}

TEST_P(BlockContainer, TruncatedMipLevelIsRefused) {
    const std::string path = at(std::string("cut") + GetParam());
    MipChainOutput chain{path, {colour(8, 8), colour(4, 4), colour(2, 2), colour(1, 1)}, {}};
    chain.options.blockFormat = BlockFormat::kBc4;
    ASSERT_TRUE(writeMipChains({&chain, 1}));
    std::vector<uint8_t> bytes = fileBytes(path);
    // DDS stores level 0 first (its tail is the last level); KTX2 stores level 0 last.
    bytes.resize(bytes.size() - 4);
    writeBytes(path, bytes);
    const Result<LoadedImage> loaded = readImage(path);
    ASSERT_FALSE(loaded);
    EXPECT_NE(loaded.error().message().find("truncated mip level"), std::string::npos)
        << loaded.error().message();
    EXPECT_NE(loaded.error().message().find(path), std::string::npos);
    EXPECT_EQ(loaded.error().kind, ErrorKind::kInput);
}

TEST_P(BlockContainer, Bc5ForAColourMapIsRefusedAndWritesNothing) {
    const std::string path = at(std::string("colour_bc5") + GetParam());
    ImageWriteOptions options;
    options.blockFormat = BlockFormat::kBc5;
    const Status s = writeImage(path, colour(8, 8), options);
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().kind, ErrorKind::kUsage);
    EXPECT_NE(s.error().message().find("bc5 holds tangent-space normal maps"), std::string::npos);
    EXPECT_FALSE(fs::exists(path));
}

TEST_P(BlockContainer, DefaultFormatFollowsTheMapKind) {
    const std::string path = at(std::string("default") + GetParam());
    Image height(8, 8, 1);
    ASSERT_TRUE(writeImage(path, height, {}));
    EXPECT_EQ(readImage(path)->info.blockFormat, "bc4");
    ImageWriteOptions normal;
    normal.metadata = {{"map", "normal"}};
    ASSERT_TRUE(writeImage(path, normalCodes(8, 8), normal));
    EXPECT_EQ(readImage(path)->info.blockFormat, "bc5");
    ASSERT_TRUE(writeImage(path, colour(8, 8), {}));
    EXPECT_EQ(readImage(path)->info.blockFormat, "bc7");
}

INSTANTIATE_TEST_SUITE_P(Containers, BlockContainer, testing::Values(".dds", ".ktx2"),
                         [](const auto& param) { return std::string(param.param + 1); });

TEST(BlockContainerErrors, UnsupportedKtx2FormatNamesIt) {
    const std::string path = at("bc4_snorm.ktx2");
    ASSERT_TRUE(writeImage(path, colour(4, 4), {}));
    std::vector<uint8_t> bytes = fileBytes(path);
    bytes[12] = 140; // VK_FORMAT_BC4_SNORM_BLOCK
    writeBytes(path, bytes);
    const Result<LoadedImage> loaded = readImage(path);
    ASSERT_FALSE(loaded);
    EXPECT_NE(loaded.error().message().find("unsupported KTX2 vkFormat 140 (BC4_SNORM)"),
              std::string::npos)
        << loaded.error().message();
}

// BC1's three-colour blocks spend code 3 on transparent black; KTX2's BC1_RGB formats store no
// alpha, so a GPU samples that code as opaque black (Vulkan's BC1_RGB_UNORM_BLOCK).
TEST(BlockContainerColour, Ktx2Bc1RgbHasNoTransparentTexels) {
    const std::string path = at("bc1.ktx2");
    ImageWriteOptions options;
    options.blockFormat = BlockFormat::kBc1; // its descriptor (BC1A) serves both vkFormats
    ASSERT_TRUE(writeImage(path, Image(4, 4, 4), options));
    std::vector<uint8_t> bytes = fileBytes(path);
    const size_t level = size_t(bytes[80]) | size_t(bytes[81]) << 8; // level 0's offset
    // color0 = black <= color1 = white: three-colour mode; codes 0, 1, 2, 3 in each row.
    const uint8_t block[8] = {0x00, 0x00, 0xFF, 0xFF, 0xE4, 0xE4, 0xE4, 0xE4};
    std::copy(std::begin(block), std::end(block), bytes.begin() + std::ptrdiff_t(level));
    for (const uint8_t vk : {uint8_t(131), uint8_t(133)}) { // BC1_RGB_UNORM, BC1_RGBA_UNORM
        SCOPED_TRACE(int(vk));
        bytes[12] = vk;
        writeBytes(path, bytes);
        const Result<LoadedImage> loaded = readImage(path);
        ASSERT_TRUE(loaded) << loaded.error().message();
        const Image& image = loaded->image;
        ASSERT_EQ(image.channels(), 4);
        for (int y = 0; y < 4; ++y) {
            EXPECT_EQ(image.at(0, y, 0), 0.0f);                    // code 0: black
            EXPECT_EQ(image.at(1, y, 0), 1.0f);                    // code 1: white
            EXPECT_NEAR(image.at(2, y, 0), 0.5f, 1.0f / 255);      // code 2: the mean
            EXPECT_EQ(image.at(3, y, 0), 0.0f);                    // code 3: black ...
            EXPECT_EQ(image.at(3, y, 3), vk == 131 ? 1.0f : 0.0f); // ... opaque only for RGB
            for (int x = 0; x < 3; ++x) EXPECT_EQ(image.at(x, y, 3), 1.0f);
        }
    }
}

TEST(BlockContainerErrors, UnsupportedDxgiFormatNamesIt) {
    const std::string path = at("bc4_snorm.dds");
    ASSERT_TRUE(writeImage(path, colour(4, 4), {}));
    std::vector<uint8_t> bytes = fileBytes(path);
    bytes[128] = 81; // DXGI_FORMAT_BC4_SNORM
    writeBytes(path, bytes);
    const Result<LoadedImage> loaded = readImage(path);
    ASSERT_FALSE(loaded);
    EXPECT_NE(loaded.error().message().find("unsupported DXGI format 81 (BC4_SNORM)"),
              std::string::npos)
        << loaded.error().message();
}

TEST(BlockContainerErrors, Ktx2LayoutFollowsTheSpecification) {
    const std::string path = at("layout.ktx2");
    MipChainOutput chain{path, {colour(8, 4), colour(4, 2), colour(2, 1), colour(1, 1)}, {}};
    chain.options.blockFormat = BlockFormat::kBc7;
    chain.options.metadata = {{"green", "gl"}};
    ASSERT_TRUE(writeMipChains({&chain, 1}));
    const std::vector<uint8_t> bytes = fileBytes(path);
    const auto u32 = [&](size_t o) {
        return uint32_t(bytes[o]) | uint32_t(bytes[o + 1]) << 8 | uint32_t(bytes[o + 2]) << 16 |
               uint32_t(bytes[o + 3]) << 24;
    };
    EXPECT_EQ(u32(12), 145u); // VK_FORMAT_BC7_UNORM_BLOCK
    EXPECT_EQ(u32(40), 4u);   // levelCount
    // Levels smallest first, 16-byte aligned, level 0 at the end of the file.
    uint64_t previous = 0;
    for (int l = 3; l >= 0; --l) {
        const uint64_t offset = u32(80 + 24 * size_t(l));
        EXPECT_EQ(offset % 16, 0u);
        EXPECT_GT(offset, previous);
        previous = offset;
    }
    EXPECT_EQ(previous + 2 * 1 * 16, bytes.size());
    // DFD: total size, colour model BC7 (134), 4x4 blocks, 16 bytes a block.
    const uint32_t dfd = u32(48);
    EXPECT_EQ(u32(dfd), 44u);
    EXPECT_EQ(u32(dfd + 12) & 0xFF, 134u);
    EXPECT_EQ(u32(dfd + 16), 0x0303u);
    EXPECT_EQ(u32(dfd + 20), 16u);
}

// --- independent decoders --------------------------------------------------------------------

namespace {

bool haveTool(const char* tool) {
    return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

// The file decoded by OpenImageIO's DDS reader (oiiotool to a float TIFF, read back by meso).
Image decodedByOpenImageIo(const std::string& dds) {
    const std::string tif = dds + ".oiio.tif";
    const std::string command = "oiiotool '" + dds + "' -d float -o '" + tif + "' >/dev/null 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    Result<LoadedImage> loaded = readImage(tif);
    EXPECT_TRUE(loaded) << (loaded ? "" : loaded.error().message());
    return loaded ? loaded->image : Image(1, 1, 1);
}

// Largest difference over the channels both images hold.
float maxDifference(const Image& a, const Image& b, int channels) {
    EXPECT_EQ(a.width(), b.width());
    EXPECT_EQ(a.height(), b.height());
    float worst = 0;
    for (size_t i = 0; i < a.pixelCount(); ++i)
        for (int c = 0; c < channels; ++c)
            worst = std::max(worst, std::abs(a.data()[i * size_t(a.channels()) + size_t(c)] -
                                             b.data()[i * size_t(b.channels()) + size_t(c)]));
    return worst;
}

} // namespace

// OpenImageIO decodes to 8-bit codes: bc4 and bc5 palette values between codes land on a
// neighbouring code (within one), bc7's 8-bit results agree exactly.
TEST(BlockContainerIndependent, OpenImageIoDecodesMesoDdsAsMesoDoes) {
    if (!haveTool("oiiotool")) GTEST_SKIP() << "oiiotool not installed";
    struct Case {
        BlockFormat format;
        Image image;
        float tolerance;
    };
    Image height(24, 16, 1);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 24; ++x)
            height.at(x, y, 0) = 0.5f + 0.45f * std::sin(x * 0.4f + y * 0.3f);
    Image rgba(24, 16, 4);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 24; ++x) {
            const Image c = colour(24, 16);
            for (int k = 0; k < 3; ++k) rgba.at(x, y, k) = c.at(x, y, k);
            rgba.at(x, y, 3) = float(x) / 23.0f;
        }
    const Case cases[] = {{BlockFormat::kBc4, height, 1.0f / 255 + 1e-6f},
                          {BlockFormat::kBc5, normalCodes(24, 16), 1.0f / 255 + 1e-6f},
                          {BlockFormat::kBc7, rgba, 1e-6f}};
    for (const Case& c : cases) {
        const std::string path = at(std::string("oiio_") + blockFormatInfo(c.format).name + ".dds");
        ImageWriteOptions options;
        options.blockFormat = c.format;
        if (c.format == BlockFormat::kBc5) options.metadata = {{"map", "normal"}};
        ASSERT_TRUE(writeImage(path, c.image, options));
        const Image meso = *decodeBlocks(readBlockTexture(path)->levels[0]);
        EXPECT_LE(maxDifference(decodedByOpenImageIo(path), meso, meso.channels()), c.tolerance)
            << blockFormatInfo(c.format).name;
    }
}

// A DDS written by another tool (nvcompress's ATI2 BC5 with its mip chain), decoded by meso and
// by OpenImageIO: level 0 agrees within OpenImageIO's 8-bit codes (one code).
TEST(BlockContainerIndependent, NvcompressDdsReadByMesoAsOpenImageIoReadsIt) {
    if (!haveTool("nvcompress") || !haveTool("oiiotool"))
        GTEST_SKIP() << "needs nvcompress, oiiotool";
    const std::string tga = at("nv_source.tga"), dds = at("nv.dds");
    ImageWriteOptions options;
    ASSERT_TRUE(writeImage(tga, normalCodes(64, 32), options));
    const std::string command =
        "nvcompress -bc5 -normal '" + tga + "' '" + dds + "' >/dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0);
    const Result<BlockTexture> texture = readBlockTexture(dds);
    ASSERT_TRUE(texture) << texture.error().message();
    EXPECT_EQ(texture->format, BlockFormat::kBc5);
    EXPECT_EQ(texture->levels.size(), 7u);
    const Image meso = *decodeBlocks(texture->levels[0]);
    EXPECT_LE(maxDifference(decodedByOpenImageIo(dds), meso, 2), 1.0f / 255 + 1e-6f);
    // And near the source: nvcompress's own error stays within a few codes.
    EXPECT_LE(maxDifference(normalCodes(64, 32), meso, 2), 12.0f / 255);
}

// The colour formats of other tools' game data, which meso reads but does not write: BC1
// (DXT1), BC2 (DXT3) and BC3 (DXT5) DDS files made by nvcompress, decoded by meso and by
// OpenImageIO: the same texels within one 8-bit code (the thirds between endpoints round), the
// same mip chain, and near the source. Flipping for the GL upload is exact.
TEST(BlockContainerIndependent, NvcompressColourDdsReadByMesoAsOpenImageIoReadsIt) {
    if (!haveTool("nvcompress") || !haveTool("oiiotool"))
        GTEST_SKIP() << "needs nvcompress, oiiotool";
    const std::string tga = at("nv_colour.tga");
    ASSERT_TRUE(writeImage(tga, colour(64, 32), {}));
    const struct {
        const char* flag;
        BlockFormat format;
    } cases[] = {
        {"-bc1", BlockFormat::kBc1}, {"-bc2", BlockFormat::kBc2}, {"-bc3", BlockFormat::kBc3}};
    for (const auto& c : cases) {
        SCOPED_TRACE(c.flag);
        const std::string dds = at(std::string("nv_colour") + c.flag + ".dds");
        const std::string command =
            std::string("nvcompress ") + c.flag + " '" + tga + "' '" + dds + "' >/dev/null 2>&1";
        ASSERT_EQ(std::system(command.c_str()), 0);
        const Result<BlockTexture> texture = readBlockTexture(dds);
        ASSERT_TRUE(texture) << texture.error().message();
        EXPECT_EQ(texture->format, c.format);
        EXPECT_EQ(texture->levels.size(), 7u);
        const Image meso = *decodeBlocks(texture->levels[0]);
        ASSERT_EQ(meso.channels(), 4);
        EXPECT_LE(maxDifference(decodedByOpenImageIo(dds), meso, 3), 1.0f / 255 + 1e-6f);
        // Near the source: 5-6-5 endpoints and four levels a block (0.108 measured for bc1).
        EXPECT_LE(maxDifference(colour(64, 32), meso, 3), 32.0f / 255);
        for (const BlockImage& level : texture->levels) {
            Result<BlockImage> flipped = flippedVertically(level);
            ASSERT_TRUE(flipped);
            const Image a = *decodeBlocks(level), b = *decodeBlocks(*flipped);
            for (int y = 0; y < a.height(); ++y)
                for (int x = 0; x < a.width(); ++x)
                    for (int k = 0; k < 4; ++k)
                        ASSERT_EQ(a.at(x, y, k), b.at(x, a.height() - 1 - y, k));
        }
        EXPECT_EQ(readImage(dds)->info.blockFormat, blockFormatInfo(c.format).name);
    }
}

} // namespace meso
