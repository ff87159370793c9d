#include <meso/filter/mip_pyramid.h>

#include <gtest/gtest.h>

#include <numeric>

namespace meso {

TEST(MipPyramid, LevelSizesRoundDownLikeOpenGl) {
    EXPECT_EQ(mipLevelCount(13, 7), 4);
    EXPECT_EQ(mipLevelCount(1, 1), 1);
    EXPECT_EQ(mipLevelCount(256, 64), 9);
    const LevelSize s1 = mipLevelSize(13, 7, 1), s2 = mipLevelSize(13, 7, 2),
                    s3 = mipLevelSize(13, 7, 3);
    EXPECT_EQ(s1.width, 6);
    EXPECT_EQ(s1.height, 3);
    EXPECT_EQ(s2.width, 3);
    EXPECT_EQ(s2.height, 1);
    EXPECT_EQ(s3.width, 1);
    EXPECT_EQ(s3.height, 1);
}

TEST(MipPyramid, AreaTapsOfEachDestinationSumToOne) {
    for (int source : {1, 2, 5, 7, 13, 64})
        for (int destination = 1; destination <= source; ++destination) {
            const auto taps = areaTaps(source, destination);
            ASSERT_EQ(int(taps.size()), destination);
            for (const auto& list : taps) {
                float sum = 0;
                for (const AxisTap& t : list) sum += t.weight;
                EXPECT_NEAR(sum, 1.0f, 1e-6f) << source << " -> " << destination;
            }
        }
}

TEST(MipPyramid, OddSizeSplitsTheMiddleTexel) {
    // 5 -> 2: destination 0 covers source [0, 2.5): texels 0, 1 whole and half of texel 2.
    const auto taps = areaTaps(5, 2);
    ASSERT_EQ(taps[0].size(), 3u);
    EXPECT_NEAR(taps[0][0].weight, 0.4f, 1e-6f);
    EXPECT_NEAR(taps[0][2].weight, 0.2f, 1e-6f);
    EXPECT_EQ(taps[1][0].source, 2);
    EXPECT_NEAR(taps[1][0].weight, 0.2f, 1e-6f);
}

TEST(MipPyramid, DownsamplingKeepsTheMeanOfNonPowerOfTwoImages) {
    Image image(13, 7, 2);
    for (int y = 0; y < 7; ++y)
        for (int x = 0; x < 13; ++x)
            image.at(x, y, 0) = float(x * x + 3 * y), image.at(x, y, 1) = 1;
    auto mean = [](const Image& im, int c) {
        double sum = 0;
        for (int y = 0; y < im.height(); ++y)
            for (int x = 0; x < im.width(); ++x) sum += im.at(x, y, c);
        return sum / double(im.pixelCount());
    };
    const double expected = mean(image, 0);
    Image level = image;
    while (level.width() > 1 || level.height() > 1) {
        level = downsampleToNextLevel(level);
        EXPECT_NEAR(mean(level, 0), expected, 1e-4 * expected);
        EXPECT_NEAR(mean(level, 1), 1.0, 1e-6); // a constant stays constant
    }
}

TEST(MipPyramid, PowerOfTwoLevelIsThePlainTwoByTwoAverage) {
    Image image(4, 4, 1);
    for (int i = 0; i < 16; ++i) image.data()[i] = float(i * i);
    const Image next = downsampleToNextLevel(image);
    EXPECT_FLOAT_EQ(next.at(1, 1, 0), (100.0f + 121.0f + 196.0f + 225.0f) / 4.0f);
}

} // namespace meso
