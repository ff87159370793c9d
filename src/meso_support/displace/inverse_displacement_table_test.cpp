#include <meso_support/displace/inverse_displacement_table.h>

#include <gtest/gtest.h>

namespace meso {
namespace {

TEST(InverseDisplacementTable, LinearSearchesGetEveryBudgetOthersOne) {
    auto variants = displaceVariants({DisplaceTechnique::kParallax, DisplaceTechnique::kPom,
                                      DisplaceTechnique::kMaxMip, DisplaceTechnique::kShell},
                                     {2, 64});
    ASSERT_EQ(variants.size(), 5u);
    EXPECT_EQ(variants[0].label(), "parallax");
    EXPECT_EQ(variants[1].label(), "pom@2");
    EXPECT_EQ(variants[1].minSteps(), 1);
    EXPECT_EQ(variants[2].label(), "pom@64");
    EXPECT_EQ(variants[2].minSteps(), 16);
    EXPECT_EQ(variants[3].label(), "maxmip");
    EXPECT_EQ(variants[4].label(), "shell@64");
}

TEST(InverseDisplacementTable, BudgetLineNamesTheCrossingAndTheBudgetBelow) {
    EXPECT_EQ(budgetReachedLine(DisplaceTechnique::kPom, {{2, 1.5}, {4, 0.61}, {8, 0.3}}),
              "- `pom` reaches a mean error under 0.5 texel at 8 max steps (4: 0.610 texel).\n");
}

TEST(InverseDisplacementTable, BudgetLineSaysWhenTheSmallestBudgetAlreadyReachesIt) {
    EXPECT_EQ(budgetReachedLine(DisplaceTechnique::kRelief, {{2, 0.4}, {4, 0.2}}),
              "- `relief` reaches a mean error under 0.5 texel at 2 max steps, the smallest "
              "budget measured.\n");
}

TEST(InverseDisplacementTable, BudgetLineSaysWhenNoBudgetReachesIt) {
    EXPECT_EQ(budgetReachedLine(DisplaceTechnique::kSteep, {{2, 3.0}, {128, 0.6}}),
              "- `steep` stays above 0.5 texel up to 128 max steps.\n");
}

TEST(InverseDisplacementTable, MaxMipGoalNeedsBothErrorAndFetches) {
    EXPECT_NE(maxMipGoalLine(0.05, 6.0, 20.0).find(": met)."), std::string::npos);
    EXPECT_NE(maxMipGoalLine(0.05, 8.0, 20.0).find("not met"), std::string::npos);
    EXPECT_NE(maxMipGoalLine(0.6, 6.0, 20.0).find("not met"), std::string::npos);
}

TEST(InverseDisplacementTable, GridPlacesCellsAndBlacksOutTheBackground) {
    Image a(2, 2, 3), b(2, 2, 3);
    a.at(1, 0, 0) = 0.5f;
    b.at(0, 1, 2) = 7.0f; // background marker
    b.at(1, 1, 1) = 0.25f;
    Image grid = imageGrid({{a}, {Image(), b}}, 2, 2);
    ASSERT_EQ(grid.width(), 4);
    ASSERT_EQ(grid.height(), 4);
    EXPECT_EQ(grid.at(1, 0, 0), 0.5f);
    EXPECT_EQ(grid.at(2, 3, 2), 0.0f);
    EXPECT_EQ(grid.at(3, 3, 1), 0.25f);
}

} // namespace
} // namespace meso
