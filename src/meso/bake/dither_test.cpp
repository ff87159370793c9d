#include <meso/bake/dither.h>

#include <gtest/gtest.h>

#include <cmath>

namespace meso {
namespace {

TEST(BakeDither, ValuesBecomeWholeCodes) {
    Image image(8, 8, 1);
    for (int i = 0; i < 64; ++i) image.data()[i] = float(i) / 63.0f;
    const Image d = ditherTo8Bit(image);
    for (float v : d.values()) EXPECT_FLOAT_EQ(v * 255.0f, std::round(v * 255.0f));
}

TEST(BakeDither, ErrorStaysBelowOneCode) {
    Image image(16, 16, 3);
    for (size_t i = 0; i < image.values().size(); ++i) image.data()[i] = float(i % 97) / 96.0f;
    const Image d = ditherTo8Bit(image);
    for (size_t i = 0; i < image.values().size(); ++i)
        EXPECT_LT(std::abs(d.data()[i] - image.data()[i]) * 255.0f, 1.0f);
}

// Over one 8 × 8 matrix the mean of a constant's codes equals it to 1/64 of a code.
TEST(BakeDither, BlockMeanKeepsTheValue) {
    for (float value : {0.1234f, 0.5f, 0.70707f, 0.999f}) {
        Image image(8, 8, 1);
        for (float& v : image.values()) v = value;
        double sum = 0;
        const Image d = ditherTo8Bit(image);
        for (float v : d.values()) sum += v;
        EXPECT_NEAR(sum / 64 * 255, value * 255, 0.5 / 64 + 1e-4) << value;
    }
}

} // namespace
} // namespace meso
