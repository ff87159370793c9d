#include <meso/displace/displace_options.h>

#include <gtest/gtest.h>

#include <limits>

namespace meso {
namespace {

DisplaceOptions withHeight() {
    DisplaceOptions options;
    options.heightMapPath = "h.png";
    return options;
}

TEST(DisplaceOptions, MissingHeightMapIsAnInputError) {
    DisplaceOptions options;
    std::vector<std::string> warnings;
    Status status = checkDisplaceOptions(DisplaceTechnique::kPom, options, true, "m.obj", warnings);
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().code, ExitCode::kInput);
    EXPECT_EQ(status.error().problem, "technique 'pom' needs a height map (--height)");
}

TEST(DisplaceOptions, ZeroAndNegativeAndNanHeightScaleAreErrors) {
    for (float scale : {0.0f, -0.1f, std::numeric_limits<float>::quiet_NaN()}) {
        DisplaceOptions options = withHeight();
        options.heightScaleMeshUnits = scale;
        std::vector<std::string> warnings;
        Status status =
            checkDisplaceOptions(DisplaceTechnique::kRelief, options, true, "m.obj", warnings);
        ASSERT_FALSE(status.ok()) << scale;
        EXPECT_EQ(status.error().file, "h.png");
        EXPECT_NE(status.error().problem.find("height scale must be positive"), std::string::npos);
    }
}

TEST(DisplaceOptions, ShellAndTessellationNeedNormals) {
    for (auto technique : {DisplaceTechnique::kShell, DisplaceTechnique::kTessellation}) {
        DisplaceOptions options = withHeight();
        std::vector<std::string> warnings;
        Status status = checkDisplaceOptions(technique, options, false, "m.obj", warnings);
        ASSERT_FALSE(status.ok());
        EXPECT_EQ(status.error().file, "m.obj");
        EXPECT_NE(status.error().problem.find("needs vertex normals"), std::string::npos);
    }
}

TEST(DisplaceOptions, PomWithoutNormalsIsFine) {
    DisplaceOptions options = withHeight();
    std::vector<std::string> warnings;
    EXPECT_TRUE(checkDisplaceOptions(DisplaceTechnique::kPom, options, false, "m.obj", warnings));
    EXPECT_TRUE(warnings.empty());
}

TEST(DisplaceOptions, ZeroAndHugeStepCountsAreClampedWithWarnings) {
    DisplaceOptions options = withHeight();
    options.minSteps = 0;
    options.maxSteps = 1000000;
    std::vector<std::string> warnings;
    ASSERT_TRUE(checkDisplaceOptions(DisplaceTechnique::kSteep, options, true, "m.obj", warnings));
    EXPECT_EQ(options.minSteps, kMinStepCount);
    EXPECT_EQ(options.maxSteps, kMaxStepCount);
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_EQ(warnings[0], "--min-steps 0 is outside [1, 1024]; using 1");
    EXPECT_EQ(warnings[1], "--max-steps 1000000 is outside [1, 1024]; using 1024");
}

TEST(DisplaceOptions, MinAboveMaxIsClampedWithAWarning) {
    DisplaceOptions options = withHeight();
    options.minSteps = 100;
    options.maxSteps = 50;
    std::vector<std::string> warnings;
    ASSERT_TRUE(checkDisplaceOptions(DisplaceTechnique::kPom, options, true, "m.obj", warnings));
    EXPECT_EQ(options.minSteps, 50);
    ASSERT_EQ(warnings.size(), 1u);
}

TEST(DisplaceOptions, NamesRoundTrip) {
    for (const std::string& name : displaceTechniqueNames())
        EXPECT_EQ(displaceTechniqueName(*displaceTechniqueFromName(name)), name);
    EXPECT_FALSE(displaceTechniqueFromName("reliefs").has_value());
}

TEST(DisplaceParameters, NonPositiveHeightScaleIsAUsageError) {
    std::map<std::string, float> values;
    std::vector<std::string> warnings;
    Status status = checkDisplaceParameters(DisplaceTechnique::kPom, values, 0.0f, warnings);
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().code, ExitCode::kUsage);
    EXPECT_EQ(status.error().problem,
              "technique 'pom' needs a positive height scale (--height-scale), got 0");
}

TEST(DisplaceParameters, StepCountsAreClampedWithWarnings) {
    std::map<std::string, float> values{{"max-steps", 0.0f}, {"shadow-steps", 1e7f}};
    std::vector<std::string> warnings;
    ASSERT_TRUE(checkDisplaceParameters(DisplaceTechnique::kRelief, values, 0.05f, warnings));
    EXPECT_EQ(values["max-steps"], 1.0f);
    EXPECT_EQ(values["shadow-steps"], 1024.0f);
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_EQ(warnings[0], "max-steps 0 is outside [1, 1024]; using 1");
}

} // namespace
} // namespace meso
