// KTX2's ASTC formats and zstd supercompression, checked field by field against the KTX 2.0
// specification's layout (header at 12, level index at 80, 24 bytes a level).
#include <meso/io/texture/ktx2_file.h>

#include <meso/core/check.h>
#include <meso/io/little_endian.h>

#include <gtest/gtest.h>

#include <zstd.h>

#include <cmath>

namespace meso {

namespace {

Image colour(int w, int h) {
    Image image(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = image.pixel(x, y);
            p[0] = float(x) / float(w), p[1] = float(y) / float(h), p[2] = 0.9f;
            p[3] = 0.5f + 0.5f * std::sin(x * 0.2f);
        }
    return image;
}

BlockTexture chain(BlockFormat format, bool srgb, int zstdLevel) {
    std::vector<Image> levels;
    for (int size = 64; size >= 1; size /= 2) levels.push_back(colour(size, size));
    Result<BlockTexture> texture = encodeBlockTexture(levels, format, srgb, {}, "t.ktx2");
    MESO_CHECK(texture.ok(), "test chain");
    texture->zstdLevel = zstdLevel;
    return *texture;
}

uint64_t levelEntry(const std::vector<uint8_t>& file, int level, int field) {
    return getU64(file, 80 + 24 * size_t(level) + 8 * size_t(field));
}

std::string errorOf(const std::vector<uint8_t>& file) {
    const Result<BlockTexture> parsed = parseKtx2File(file, "x.ktx2");
    return parsed ? std::string() : parsed.error().message();
}

} // namespace

// VK_FORMAT_ASTC_6x6_SRGB_BLOCK = 166, KHR_DF_MODEL_ASTC = 162, the 6x6 block in the DFD.
TEST(Ktx2File, AstcFormatAndDescriptor) {
    const BlockTexture texture = chain(BlockFormat::kAstc6x6, true, 0);
    const std::vector<uint8_t> file = ktx2FileBytes(texture);
    EXPECT_EQ(getU32(file, 12), 166u);
    EXPECT_EQ(getU32(file, 44), 0u);
    const size_t dfd = getU32(file, 48);
    EXPECT_EQ(getU32(file, dfd + 12) & 0xFF, 162u);           // colour model
    EXPECT_EQ(getU32(file, dfd + 12) >> 16 & 0xFF, 2u);       // sRGB transfer
    EXPECT_EQ(getU32(file, dfd + 16), 5u | 5u << 8);          // 6 x 6 x 1 x 1, minus one
    EXPECT_EQ(getU32(file, dfd + 20) & 0xFF, 16u);            // bytesPlane0
    EXPECT_EQ(getU32(file, dfd + 24 + 4) >> 16 & 0xFF, 127u); // one 128-bit sample
    for (int l = 0; l < 7; ++l) EXPECT_EQ(levelEntry(file, l, 0) % 16, 0u) << l;
    const Result<BlockTexture> parsed = parseKtx2File(file, "a.ktx2");
    ASSERT_TRUE(parsed.ok()) << parsed.error().message();
    EXPECT_EQ(parsed->format, BlockFormat::kAstc6x6);
    EXPECT_TRUE(parsed->srgb);
    EXPECT_EQ(parsed->levels, texture.levels);
    EXPECT_EQ(ktx2FileBytes(chain(BlockFormat::kAstc8x5, false, 0))[12], 167);
}

// Scheme 2: each level one zstd frame (byteLength) inflating to uncompressedByteLength, no
// alignment padding, the same DFD, and the levels read back exactly.
TEST(Ktx2File, ZstdLevelsFollowTheSpecification) {
    for (const BlockFormat format : {BlockFormat::kBc7, BlockFormat::kAstc4x4}) {
        const BlockTexture plain = chain(format, false, 0);
        const BlockTexture packed = chain(format, false, 9);
        const std::vector<uint8_t> a = ktx2FileBytes(plain), b = ktx2FileBytes(packed);
        EXPECT_EQ(getU32(b, 44), 2u);
        const size_t dfd = getU32(a, 48), dfdLength = getU32(a, 52);
        EXPECT_EQ(std::vector<uint8_t>(a.begin() + long(dfd), a.begin() + long(dfd + dfdLength)),
                  std::vector<uint8_t>(b.begin() + long(getU32(b, 48)),
                                       b.begin() + long(getU32(b, 48) + dfdLength)));
        EXPECT_LT(b.size(), a.size());
        size_t end = 0;
        for (int l = 6; l >= 0; --l) {
            const uint64_t offset = levelEntry(b, l, 0), length = levelEntry(b, l, 1);
            EXPECT_EQ(levelEntry(b, l, 2), plain.levels[size_t(l)].bytes.size());
            if (end) {
                EXPECT_EQ(offset, end) << "no padding between supercompressed levels";
            }
            end = offset + length;
            std::vector<uint8_t> inflated(levelEntry(b, l, 2));
            EXPECT_EQ(ZSTD_decompress(inflated.data(), inflated.size(), b.data() + offset, length),
                      inflated.size());
            EXPECT_EQ(inflated, plain.levels[size_t(l)].bytes);
        }
        EXPECT_EQ(end, b.size());
        const Result<BlockTexture> parsed = parseKtx2File(b, "z.ktx2");
        ASSERT_TRUE(parsed.ok()) << parsed.error().message();
        EXPECT_EQ(parsed->levels, plain.levels);
        EXPECT_EQ(parsed->supercompression, "zstd");
    }
}

TEST(Ktx2File, TruncatedZstdLevelIsAnInputError) {
    std::vector<uint8_t> file = ktx2FileBytes(chain(BlockFormat::kBc7, false, 3));
    setU64(file, 80 + 8, levelEntry(file, 0, 1) - 5); // level 0's frame loses its last bytes
    EXPECT_NE(errorOf(file).find("mip level 0: zstd data damaged or truncated"), std::string::npos)
        << errorOf(file);
    file = ktx2FileBytes(chain(BlockFormat::kBc7, false, 3));
    file.resize(file.size() - 3);
    EXPECT_NE(errorOf(file).find("truncated mip level 0"), std::string::npos) << errorOf(file);
    file = ktx2FileBytes(chain(BlockFormat::kBc7, false, 3));
    setU64(file, 80 + 16, levelEntry(file, 0, 2) + 16); // uncompressedByteLength off by a block
    EXPECT_NE(errorOf(file).find("mip level 0 holds"), std::string::npos) << errorOf(file);
}

TEST(Ktx2File, DescriptorThatDisagreesWithVkFormatIsAnInputError) {
    const std::vector<uint8_t> good = ktx2FileBytes(chain(BlockFormat::kAstc6x6, false, 0));
    const size_t dfd = getU32(good, 48);
    std::vector<uint8_t> file = good;
    file[dfd + 12] = 134; // BC7's colour model
    EXPECT_NE(errorOf(file).find("does not match vkFormat 165: colour model 134"),
              std::string::npos)
        << errorOf(file);
    file = good;
    file[dfd + 16] = 3; // a 4-wide block
    EXPECT_NE(errorOf(file).find("texel block 4 x 6"), std::string::npos) << errorOf(file);
    file = good;
    file[dfd + 14] = 2; // sRGB transfer on a UNORM format
    EXPECT_NE(errorOf(file).find("transfer function 2"), std::string::npos) << errorOf(file);
    file = good;
    setU32(file, dfd, 7); // dfdTotalSize against dfdByteLength
    EXPECT_NE(errorOf(file).find("size fields"), std::string::npos) << errorOf(file);
}

TEST(Ktx2File, UnalignedUncompressedLevelIsAnInputError) {
    std::vector<uint8_t> file = ktx2FileBytes(chain(BlockFormat::kAstc4x4, false, 0));
    setU64(file, 80, levelEntry(file, 0, 0) - 4);
    EXPECT_NE(errorOf(file).find("not aligned to 16 bytes"), std::string::npos) << errorOf(file);
}

} // namespace meso
