#include <meso_support/displace/displace_technique.h>

#include <gtest/gtest.h>

namespace meso {
namespace {

TEST(DisplaceTechnique, NamesRoundTrip) {
    for (const std::string& name : displaceTechniqueNames())
        EXPECT_EQ(displaceTechniqueName(*displaceTechniqueFromName(name)), name);
    EXPECT_FALSE(displaceTechniqueFromName("reliefs").has_value());
}

TEST(DisplaceTechnique, OnlyTheMarchersTakeStepBudgets) {
    EXPECT_TRUE(usesSteps(DisplaceTechnique::kPom));
    EXPECT_TRUE(usesSteps(DisplaceTechnique::kShell));
    EXPECT_FALSE(usesSteps(DisplaceTechnique::kParallax));
    EXPECT_FALSE(usesSteps(DisplaceTechnique::kGroundTruth));
}

} // namespace
} // namespace meso
