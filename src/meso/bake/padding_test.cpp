#include <meso/bake/padding.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace meso {
namespace {

// A 32 × 32 single-channel image with a 4 × 4 island of value 0.75 at (10..13, 10..13).
struct Island {
    Image image{32, 32, 1};
    std::vector<uint8_t> filled = std::vector<uint8_t>(32 * 32, 0);
    Island() {
        for (int y = 10; y < 14; ++y)
            for (int x = 10; x < 14; ++x) image.at(x, y, 0) = 0.75f, filled[size_t(y * 32 + x)] = 1;
    }
};

// Chebyshev distance from (x, y) to the island.
int ringOf(int x, int y) {
    const int dx = x < 10 ? 10 - x : (x > 13 ? x - 13 : 0);
    const int dy = y < 10 ? 10 - y : (y > 13 ? y - 13 : 0);
    return std::max(dx, dy);
}

TEST(BakePadding, FillsExactlyTheRequestedRings) {
    Island island;
    padImage(island.image, island.filled, 3, false);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            const bool inside = ringOf(x, y) <= 3;
            EXPECT_EQ(island.filled[size_t(y * 32 + x)], inside ? 1 : 0) << x << "," << y;
            EXPECT_FLOAT_EQ(island.image.at(x, y, 0), inside ? 0.75f : 0.0f) << x << "," << y;
        }
}

TEST(BakePadding, FullFillsEverything) {
    Island island;
    padImage(island.image, island.filled, kPadFull, false);
    for (float v : island.image.values()) EXPECT_FLOAT_EQ(v, 0.75f);
}

TEST(BakePadding, IslandTexelsNeverChange) {
    // Two islands of different values: padding between them must not touch either.
    Image image(16, 4, 1);
    std::vector<uint8_t> filled(64, 0);
    for (int y = 0; y < 4; ++y) {
        image.at(0, y, 0) = 0.2f, filled[size_t(y * 16)] = 1;
        image.at(15, y, 0) = 0.9f, filled[size_t(y * 16 + 15)] = 1;
    }
    padImage(image, filled, kPadFull, false);
    for (int y = 0; y < 4; ++y) {
        EXPECT_EQ(image.at(0, y, 0), 0.2f);
        EXPECT_EQ(image.at(15, y, 0), 0.9f);
        EXPECT_FLOAT_EQ(image.at(5, y, 0), 0.2f);  // nearer the left island
        EXPECT_FLOAT_EQ(image.at(10, y, 0), 0.9f); // nearer the right island
    }
}

TEST(BakePadding, UnitVectorsStayUnit) {
    // Two encoded normals, +x and +y, meet between their islands: the mean is renormalized.
    Image image(3, 1, 3);
    std::vector<uint8_t> filled = {1, 0, 1};
    image.at(0, 0, 0) = 1.0f, image.at(0, 0, 1) = 0.5f, image.at(0, 0, 2) = 0.5f;
    image.at(2, 0, 0) = 0.5f, image.at(2, 0, 1) = 1.0f, image.at(2, 0, 2) = 0.5f;
    padImage(image, filled, 1, true);
    const float s = 0.5f * std::sqrt(0.5f) + 0.5f;
    EXPECT_NEAR(image.at(1, 0, 0), s, 1e-6f);
    EXPECT_NEAR(image.at(1, 0, 1), s, 1e-6f);
    EXPECT_NEAR(image.at(1, 0, 2), 0.5f, 1e-6f);
}

} // namespace
} // namespace meso
