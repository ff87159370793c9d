#include <meso/io/texture/mip_chain_io.h>

#include <meso/filter/mip_pyramid.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace meso {

namespace {

std::filesystem::path scratch(const std::string& name) {
    const char* binary = std::getenv("MESO_BINARY_DIR");
    const std::filesystem::path dir =
        std::filesystem::path(binary ? binary : ".") / "test-scratch" / ("mip-chain-io-" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

std::vector<Image> ramps(int width, int height, int channels) {
    Image base(width, height, channels);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < channels; ++c)
                base.at(x, y, c) = float(x + 2 * y + c) / float(width + 2 * height + channels);
    std::vector<Image> levels{base};
    while (levels.back().width() > 1 || levels.back().height() > 1)
        levels.push_back(downsampleToNextLevel(levels.back()));
    return levels;
}

size_t fileCount(const std::filesystem::path& dir) {
    size_t n = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++n;
    return n;
}

} // namespace

TEST(MipChainIo, ExrHoldsEveryNonPowerOfTwoLevelInOneFile) {
    const auto dir = scratch("exr");
    MipChainOutput out{(dir / "chain.exr").string(), ramps(13, 6, 4), {}};
    out.options.bits = 32;
    ASSERT_TRUE(writeMipChains(std::span(&out, 1)).ok());
    EXPECT_EQ(fileCount(dir), 1u);
    const Result<std::vector<Image>> back = readMipLevels(out.path);
    ASSERT_TRUE(back.ok());
    ASSERT_EQ(back->size(), out.levels.size());
    for (size_t l = 0; l < out.levels.size(); ++l) EXPECT_EQ((*back)[l], out.levels[l]) << l;
}

TEST(MipChainIo, TiffHoldsEveryLevelInOneFile) {
    const auto dir = scratch("tif");
    MipChainOutput out{(dir / "chain.tif").string(), ramps(8, 8, 3), {}};
    out.options.bits = 32;
    ASSERT_TRUE(writeMipChains(std::span(&out, 1)).ok());
    const Result<std::vector<Image>> back = readMipLevels(out.path);
    ASSERT_TRUE(back.ok());
    ASSERT_EQ(back->size(), 4u);
    EXPECT_EQ((*back)[2], out.levels[2]);
}

TEST(MipChainIo, PngGetsOneFilePerLevel) {
    const auto dir = scratch("png");
    MipChainOutput out{(dir / "n.png").string(), ramps(4, 2, 3), {}};
    out.options.bits = 16;
    ASSERT_TRUE(writeMipChains(std::span(&out, 1)).ok());
    const auto names = mipChainFiles(out.path, 3);
    ASSERT_EQ(names.size(), 3u);
    EXPECT_EQ(std::filesystem::path(names[2]).filename(), "n_mip2.png");
    for (const std::string& name : names) EXPECT_TRUE(std::filesystem::exists(name)) << name;
    EXPECT_EQ(fileCount(dir), 3u);
    const Result<std::vector<Image>> level1 = readMipLevels(names[1]);
    ASSERT_TRUE(level1.ok());
    EXPECT_EQ((*level1)[0].width(), 2);
    EXPECT_NEAR((*level1)[0].at(1, 0, 2), out.levels[1].at(1, 0, 2), 1.0f / 65535.0f);
}

TEST(MipChainIo, HdrRefusesFourChannelsAndWritesNothing) {
    const auto dir = scratch("hdr");
    const MipChainOutput out{(dir / "n.hdr").string(), ramps(4, 4, 4), {}};
    const Status status = writeMipChains(std::span(&out, 1));
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().kind, ErrorKind::kOutput);
    EXPECT_NE(status.error().problem.find("three channels"), std::string::npos);
    EXPECT_EQ(fileCount(dir), 0u);
}

TEST(MipChainIo, AFailingChainLeavesNoFileOfTheOthers) {
    const auto dir = scratch("all-or-nothing");
    std::vector<MipChainOutput> chains{{(dir / "a.exr").string(), ramps(4, 4, 3), {}},
                                       {(dir / "b.png").string(), ramps(4, 4, 3), {}}};
    chains[1].levels[1] = Image(3, 3, 3); // not half of level 0
    const Status status = writeMipChains(chains);
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.error().problem.find("does not halve"), std::string::npos);
    EXPECT_EQ(fileCount(dir), 0u);
}

TEST(MipChainIo, StemSuffixGoesBeforeTheExtension) {
    EXPECT_EQ(withStemSuffix("out/n.exr", "_lobe1"), "out/n_lobe1.exr");
    EXPECT_TRUE(holdsMipLevels("A.EXR"));
    EXPECT_FALSE(holdsMipLevels("a.png"));
}

} // namespace meso
