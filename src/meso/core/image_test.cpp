#include <meso/core/image.h>

#include <gtest/gtest.h>

namespace meso {

TEST(Image, Unorm8RoundTripIsExact) {
    std::vector<uint8_t> codes(256);
    for (int i = 0; i < 256; ++i) codes[size_t(i)] = uint8_t(i);
    const Image image = fromUnorm8(codes, 16, 16, 1);
    EXPECT_EQ(toUnorm8(image), codes);
}

TEST(Image, Unorm16RoundTripIsExact) {
    std::vector<uint16_t> codes(4096);
    for (int i = 0; i < 4096; ++i) codes[size_t(i)] = uint16_t(i * 16 + 3);
    EXPECT_EQ(toUnorm16(fromUnorm16(codes, 64, 64, 1)), codes);
}

TEST(Image, SrgbCurveInvertsAndHitsKnownPoints) {
    EXPECT_NEAR(srgbToLinear(0.5f), 0.214041f, 1e-5f);
    for (int i = 0; i <= 100; ++i) {
        const float v = float(i) / 100.0f;
        EXPECT_NEAR(linearToSrgb(srgbToLinear(v)), v, 1e-5f);
    }
}

TEST(Image, SrgbAppliesToColourNotAlpha) {
    const std::vector<uint8_t> codes = {128, 128, 128, 128};
    const Image image = fromUnorm8(codes, 1, 1, 4, true);
    EXPECT_NEAR(image.at(0, 0, 0), srgbToLinear(128 / 255.0f), 1e-6f);
    EXPECT_NEAR(image.at(0, 0, 3), 128 / 255.0f, 1e-6f);
}

TEST(Image, QuantizeClampsAndMapsNanToZero) {
    EXPECT_EQ(quantizeUnorm8(-1.0f), 0);
    EXPECT_EQ(quantizeUnorm8(2.0f), 255);
    EXPECT_EQ(quantizeUnorm8(std::numeric_limits<float>::quiet_NaN()), 0);
    EXPECT_EQ(quantizeUnorm16(0.5f), 32768);
}

TEST(Image, RowAndChannelViews) {
    Image image(3, 2, 2);
    image.at(2, 1, 1) = 7.0f;
    EXPECT_EQ(image.row(1).size(), 6u);
    EXPECT_EQ(image.row(1)[5], 7.0f);
    const Image plane = image.channel(1);
    EXPECT_EQ(plane.at(2, 1, 0), 7.0f);
    Image other(3, 2, 2);
    other.setChannel(1, plane);
    EXPECT_EQ(other, image);
}

} // namespace meso
