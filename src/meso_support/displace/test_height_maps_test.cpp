#include <meso_support/displace/test_height_maps.h>

#include <gtest/gtest.h>

#include <algorithm>

namespace meso {
namespace {

TEST(TestHeightMaps, AllStayInTheUnitRange) {
    for (const std::string& name : testHeightMapNames()) {
        Image image = makeTestHeightMap(*testHeightMapFromName(name), 64);
        auto [lo, hi] = std::minmax_element(image.values().begin(), image.values().end());
        EXPECT_GE(*lo, 0.0f) << name;
        EXPECT_LE(*hi, 1.0f) << name;
        EXPECT_GT(*hi - *lo, 0.5f) << name; // each has real relief
    }
}

TEST(TestHeightMaps, StepIsSharpAtHalfWidth) {
    Image image = makeTestHeightMap(TestHeightMap::kStep, 64);
    EXPECT_EQ(image.at(31, 10, 0), 0.0f);
    EXPECT_EQ(image.at(32, 10, 0), 1.0f);
    EXPECT_EQ(image.at(55, 10, 0), 1.0f);
    EXPECT_EQ(image.at(56, 10, 0), 0.0f);
}

TEST(TestHeightMaps, SpikesAreThin) {
    // Cone radius 1.5 texels: at most 9 texels of each 8 × 8-texel lattice cell are above 0.
    Image image = makeTestHeightMap(TestHeightMap::kSpikes, 64);
    int raised = int(std::count_if(image.values().begin(), image.values().end(),
                                   [](float h) { return h > 0.0f; }));
    EXPECT_GT(raised, 0);
    EXPECT_LE(raised, 64 * 9);
}

TEST(TestHeightMaps, BumpsTileSeamlessly) {
    // Periodic: the left and right columns differ no more than neighbouring columns inside.
    Image image = makeTestHeightMap(TestHeightMap::kSmoothBumps, 64);
    for (int y = 0; y < 64; ++y) EXPECT_NEAR(image.at(0, y, 0), image.at(63, y, 0), 0.05f);
}

} // namespace
} // namespace meso
