#include <meso_support/maps/texture_bench.h>

#include <meso_support/core/command_timing.h>
#include <support/test_support.h>

#include <gtest/gtest.h>

#include <cmath>

namespace meso {
namespace {

// An error of 0.1 in every sample of the chosen channels is 20 dB; other channels do not count.
TEST(TextureBench, PsnrOfAConstantErrorIsAnalytic) {
    Image a(4, 3, 4), b(4, 3, 3);
    for (size_t i = 0; i < a.pixelCount(); ++i)
        for (int c = 0; c < 4; ++c) a.data()[4 * i + size_t(c)] = 0.5f;
    for (size_t i = 0; i < b.pixelCount(); ++i) {
        b.data()[3 * i] = 0.9f;     // channel 0: off by 0.4
        b.data()[3 * i + 1] = 0.4f; // channel 1: off by 0.1
        b.data()[3 * i + 2] = 0.6f; // channel 2: off by 0.1
    }
    EXPECT_NEAR(psnr(a, b, 1, 2), 20.0, 1e-5);
    EXPECT_NEAR(psnr(a, b, 0, 1), -20 * std::log10(0.4), 1e-5);
    EXPECT_NEAR(psnr(a, a, 0, 4), 200.0, 1e-9); // the floor of 1e-20
}

TEST(TextureBench, BricksWithGrainTilesTheSample) {
    const Image h = bricksWithGrain(test::sourcePath(""), 64);
    ASSERT_EQ(h.width(), 64);
    ASSERT_EQ(h.channels(), 1);
    // Four tiles a side: texel (x, y) and (x + 16, y) read the same sample texel, and the grain
    // is all that differs.
    const double grain = 0.02 * (std::sin(20 * 0.9) - std::sin(4 * 0.9)) * std::sin(5 * 1.3);
    EXPECT_NEAR(h.at(20, 5, 0) - h.at(4, 5, 0), grain, 1e-6);
}

TEST(CommandTiming, FindsCommandsOnThePath) {
    EXPECT_TRUE(haveCommand("sh"));
    EXPECT_FALSE(haveCommand("meso-no-such-command"));
    const RunTime t = medianRun("true", 3);
    EXPECT_GE(t.wall, 0.0);
    EXPECT_GE(t.cpu, 0.0);
}

} // namespace
} // namespace meso
