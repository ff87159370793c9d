#include <meso/maps/dither.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace meso {
namespace {

TEST(DitheredTo8Bit, ValuesBecomeWholeCodes) {
    Image image(8, 8, 1);
    for (int i = 0; i < 64; ++i) image.data()[i] = float(i) / 63.0f;
    const Image d = ditheredTo8Bit(image, Dither::kOrdered);
    for (float v : d.values()) EXPECT_FLOAT_EQ(v * 255.0f, std::round(v * 255.0f));
}

TEST(DitheredTo8Bit, ErrorStaysBelowOneCode) {
    Image image(16, 16, 3);
    for (size_t i = 0; i < image.values().size(); ++i) image.data()[i] = float(i % 97) / 96.0f;
    const Image d = ditheredTo8Bit(image, Dither::kOrdered);
    for (size_t i = 0; i < image.values().size(); ++i)
        EXPECT_LT(std::abs(d.data()[i] - image.data()[i]) * 255.0f, 1.0f);
}

// Over one 8 × 8 matrix the mean of a constant's codes equals it to 1/64 of a code.
TEST(DitheredTo8Bit, BlockMeanKeepsTheValue) {
    for (float value : {0.1234f, 0.5f, 0.70707f, 0.999f}) {
        Image image(8, 8, 1);
        for (float& v : image.values()) v = value;
        double sum = 0;
        const Image d = ditheredTo8Bit(image, Dither::kOrdered);
        for (float v : d.values()) sum += v;
        EXPECT_NEAR(sum / 64 * 255, value * 255, 0.5 / 64 + 1e-4) << value;
    }
}

// Rounding to nearest where no dither is asked for; the blue-noise mask keeps values too.
TEST(DitheredTo8Bit, NoneRoundsAndBlueNoiseStaysWithinOneCode) {
    Image image(70, 3, 2);
    for (size_t i = 0; i < image.values().size(); ++i) image.data()[i] = float(i % 89) / 88.0f;
    const Image rounded = ditheredTo8Bit(image, Dither::kNone);
    const Image blue = ditheredTo8Bit(image, Dither::kBlueNoise);
    for (size_t i = 0; i < image.values().size(); ++i) {
        EXPECT_EQ(rounded.data()[i], std::round(image.data()[i] * 255.0f) / 255.0f) << i;
        EXPECT_LT(std::abs(blue.data()[i] - image.data()[i]) * 255.0f, 1.0f) << i;
        EXPECT_EQ(blue.data()[i] * 255.0f,
                  std::clamp(std::floor(image.data()[i] * 255.0f +
                                        ditherThreshold(Dither::kBlueNoise, int(i / 2) % 70,
                                                        int(i / 2) / 70, int(i % 2))),
                             0.0f, 255.0f))
            << i;
    }
}

} // namespace
} // namespace meso
