#include <meso/bake/padding.h>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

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
    padImage(island.image, island.filled, 3, PadBlend::kMean);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            const bool inside = ringOf(x, y) <= 3;
            EXPECT_EQ(island.filled[size_t(y * 32 + x)], inside ? 1 : 0) << x << "," << y;
            EXPECT_FLOAT_EQ(island.image.at(x, y, 0), inside ? 0.75f : 0.0f) << x << "," << y;
        }
}

TEST(BakePadding, FullFillsEverything) {
    Island island;
    padImage(island.image, island.filled, kPadFull, PadBlend::kMean);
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
    padImage(image, filled, kPadFull, PadBlend::kMean);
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
    padImage(image, filled, 1, PadBlend::kUnitVectors);
    const float s = 0.5f * std::sqrt(0.5f) + 0.5f;
    EXPECT_NEAR(image.at(1, 0, 0), s, 1e-6f);
    EXPECT_NEAR(image.at(1, 0, 1), s, 1e-6f);
    EXPECT_NEAR(image.at(1, 0, 2), 0.5f, 1e-6f);
}

TEST(BakePadding, IdsAreCopiedNeverBlended) {
    // Two id colours meet between their islands: the texel takes the first neighbour's colour
    // in row order, and every padded texel holds one of the two exactly.
    Image image(7, 2, 3);
    std::vector<uint8_t> filled(14, 0);
    for (int y = 0; y < 2; ++y) {
        filled[size_t(y) * 7] = filled[size_t(y) * 7 + 6] = 1;
        for (int c = 0; c < 3; ++c) image.at(0, y, c) = 0.2f, image.at(6, y, c) = 0.6f;
    }
    padImage(image, filled, kPadFull, PadBlend::kFirst);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 7; ++x) EXPECT_EQ(image.at(x, y, 0), x < 4 ? 0.2f : 0.6f) << x;
}

// The definition, scanned over the whole image ring after ring: every empty texel with an
// 8-neighbour filled before this ring takes the mean of those neighbours (renormalized for
// unit vectors).
void padByFullScans(Image& image, std::vector<uint8_t>& filled, int rings, bool unitVectors) {
    const int w = image.width(), h = image.height(), channels = image.channels();
    for (int k = 1; rings == kPadFull || k <= rings; ++k) {
        const std::vector<uint8_t> before = filled;
        bool any = false;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                if (before[size_t(y * w + x)]) continue;
                float sum[4] = {0, 0, 0, 0};
                int count = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int nx = x + dx, ny = y + dy;
                        if ((!dx && !dy) || nx < 0 || ny < 0 || nx >= w || ny >= h ||
                            !before[size_t(ny * w + nx)])
                            continue;
                        for (int c = 0; c < channels; ++c) sum[c] += image.at(nx, ny, c);
                        ++count;
                    }
                if (!count) continue;
                for (int c = 0; c < channels; ++c) sum[c] /= float(count);
                if (unitVectors) {
                    float n[3], length2 = 0;
                    for (int c = 0; c < 3; ++c) n[c] = 2 * sum[c] - 1, length2 += n[c] * n[c];
                    const float length = std::sqrt(length2);
                    if (length > 0)
                        for (int c = 0; c < 3; ++c) sum[c] = 0.5f * n[c] / length + 0.5f;
                }
                for (int c = 0; c < channels; ++c) image.at(x, y, c) = sum[c];
                filled[size_t(y * w + x)] = 1;
                any = true;
            }
        if (!any) break;
    }
}

// Random islands of random unit vectors: the front-based dilation equals the full scans bit
// for bit, for a few rings and for `full`.
TEST(BakePadding, FrontsEqualFullScansOfTheDefinition) {
    std::mt19937 random(3);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const int w = 61, h = 37;
    Image image(w, h, 3);
    std::vector<uint8_t> filled(size_t(w * h), 0);
    for (int i = 0; i < 9; ++i) { // rectangles
        const int x0 = int(unit(random) * w), y0 = int(unit(random) * h);
        const int x1 = std::min(w, x0 + 1 + int(unit(random) * 8));
        const int y1 = std::min(h, y0 + 1 + int(unit(random) * 6));
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
                const glm::vec3 n =
                    glm::normalize(glm::vec3(unit(random) - 0.5f, unit(random) - 0.5f, 1.0f));
                for (int c = 0; c < 3; ++c) image.at(x, y, c) = 0.5f * n[c] + 0.5f;
                filled[size_t(y * w + x)] = 2; // any non-zero value marks an island
            }
    }
    for (const int rings : {4, kPadFull}) {
        Image fast = image, reference = image;
        std::vector<uint8_t> fastFilled = filled, referenceFilled = filled;
        padImage(fast, fastFilled, rings, PadBlend::kUnitVectors);
        padByFullScans(reference, referenceFilled, rings, true);
        EXPECT_EQ(fast.values().size(), reference.values().size());
        for (size_t i = 0; i < fast.values().size(); ++i)
            ASSERT_EQ(fast.values()[i], reference.values()[i])
                << "value " << i << ", rings " << rings;
        for (size_t t = 0; t < filled.size(); ++t)
            EXPECT_EQ(fastFilled[t] != 0, referenceFilled[t] != 0) << t;
    }
}

} // namespace
} // namespace meso
