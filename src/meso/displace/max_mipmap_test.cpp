#include <meso/displace/max_mipmap.h>
#include <meso_support/displace/test_height_maps.h>

#include <gtest/gtest.h>

#include <algorithm>

namespace meso {
namespace {

TEST(MaxMipmap, LevelSizesHalveUpToOne) {
    Image image(48, 20, 1);
    MaxMipmap mips = buildMaxMipmap(HeightField{&image, HeightWrap::kRepeat});
    ASSERT_EQ(mips.levelCount(), 7); // 48, 24, 12, 6, 3, 2, 1
    EXPECT_EQ(mips.levels[1].width(), 24);
    EXPECT_EQ(mips.levels[1].height(), 10);
    EXPECT_EQ(mips.levels[4].width(), 3);
    EXPECT_EQ(mips.levels[4].height(), 2);
    EXPECT_EQ(mips.levels.back().width(), 1);
    EXPECT_EQ(mips.levels.back().height(), 1);
}

TEST(MaxMipmap, TopIsTheGlobalMaximum) {
    Image image = makeTestHeightMap(TestHeightMap::kBricks, 64);
    MaxMipmap mips = buildMaxMipmap(HeightField{&image, HeightWrap::kRepeat});
    float expected = *std::max_element(image.values().begin(), image.values().end());
    EXPECT_FLOAT_EQ(mips.levels.back().at(0, 0, 0), expected);
}

TEST(MaxMipmap, EveryNodeBoundsTheCellCornersBelowIt) {
    Image image = makeTestHeightMap(TestHeightMap::kSpikes, 32);
    HeightField field{&image, HeightWrap::kRepeat};
    MaxMipmap mips = buildMaxMipmap(field);
    for (int level = 0; level < mips.levelCount(); ++level) {
        const int size = 1 << level;
        for (int j = 0; j < 32; ++j) {
            for (int i = 0; i < 32; ++i) {
                float node = mips.levels[size_t(level)].at(i / size, j / size, 0);
                for (int dy = 0; dy < 2; ++dy)
                    for (int dx = 0; dx < 2; ++dx)
                        ASSERT_GE(node, field.texel(i + dx, j + dy))
                            << level << " " << i << " " << j;
            }
        }
    }
}

TEST(MaxMipmap, CellCornersWrapAcrossTheEdge) {
    // The last cell's right corners are texel column 0 under repeat, column W - 1 under clamp.
    Image image(4, 4, 1);
    image.at(0, 0, 0) = 1.0f;
    EXPECT_FLOAT_EQ(buildMaxMipmap(HeightField{&image, HeightWrap::kRepeat}).levels[0].at(3, 3, 0),
                    1.0f);
    EXPECT_FLOAT_EQ(buildMaxMipmap(HeightField{&image, HeightWrap::kClamp}).levels[0].at(3, 3, 0),
                    0.0f);
}

} // namespace
} // namespace meso
