// The input checks techniques apply for every front end (checkInput before loading, prepare on
// the scene): the displacement techniques' height scale, step clamps and vertex normals. No GL
// is needed: the checks come before any GL work.
#include <meso/render/technique_registry.h>

#include <meso/mesh/mesh.h>

#include <gtest/gtest.h>

#include <limits>

namespace meso::render {
namespace {

std::unique_ptr<Technique> make(const std::string& name) {
    Result<std::unique_ptr<Technique>> created = createTechnique(name);
    return std::move(*created);
}

TEST(TechniqueInput, NonPositiveHeightScaleIsAUsageErrorForDisplacement) {
    for (float scale : {0.0f, -0.1f, std::numeric_limits<float>::quiet_NaN()}) {
        std::map<std::string, float> parameters;
        std::vector<std::string> warnings;
        Material material;
        material.heightScale = scale;
        const Status s = make("relief")->checkInput(parameters, material, warnings);
        ASSERT_FALSE(s.ok()) << scale;
        EXPECT_EQ(s.error().kind, ErrorKind::kUsage);
        EXPECT_NE(s.error().problem.find("technique 'relief' needs a positive height scale "
                                         "(--height-scale)"),
                  std::string::npos);
    }
}

TEST(TechniqueInput, StepCountsAreClampedWithOneWarningEach) {
    std::map<std::string, float> parameters = {
        {"max-steps", 0}, {"shadow-steps", 5000}, {"binary-steps", 40}, {"min-steps", 64}};
    std::vector<std::string> warnings;
    ASSERT_TRUE(make("pom")->checkInput(parameters, Material{}, warnings).ok());
    EXPECT_EQ(parameters["max-steps"], 1.0f);
    EXPECT_EQ(parameters["shadow-steps"], 1024.0f);
    EXPECT_EQ(parameters["binary-steps"], 32.0f);
    EXPECT_EQ(parameters["min-steps"], 64.0f);
    ASSERT_EQ(warnings.size(), 3u);
    EXPECT_EQ(warnings[0], "max-steps 0 is outside [1, 1024]; using 1");
}

TEST(TechniqueInput, ShadingTechniquesCheckNothing) {
    std::map<std::string, float> parameters = {{"max-steps", 0}};
    std::vector<std::string> warnings;
    Material material;
    material.heightScale = 0;
    EXPECT_TRUE(make("phong")->checkInput(parameters, material, warnings).ok());
    EXPECT_TRUE(warnings.empty());
}

TEST(TechniqueInput, ShellAndTessellationNeedTheMeshsOwnNormals) {
    Mesh mesh;
    TechniqueScene scene;
    scene.mesh = &mesh;
    scene.meshPath = "m.obj";
    scene.meshHasNormals = false;
    for (const char* name : {"shell", "tessellation"}) {
        const Status s = make(name)->prepare(scene);
        ASSERT_FALSE(s.ok()) << name;
        EXPECT_EQ(s.error().kind, ErrorKind::kInput);
        EXPECT_EQ(s.error().file, "m.obj");
        EXPECT_NE(s.error().problem.find("needs vertex normals"), std::string::npos);
    }
}

TEST(TechniqueInput, ParameterSlotsComeFromTheTableOrder) {
    const std::unique_ptr<Technique> pom = make("pom");
    EXPECT_EQ(parameterSlot(pom->info(), "min-steps"), 0);
    EXPECT_EQ(parameterSlot(pom->info(), "output"), 13);
    EXPECT_EQ(parameterSlot(pom->info(), "nope"), -1);
    const std::string defines = parameterDefines(pom->info());
    EXPECT_NE(defines.find("#define MESO_PARAM_MAX_STEPS 1\n"), std::string::npos);
    EXPECT_NE(defines.find("#define MESO_PARAM_PIXELS_PER_EDGE 12\n"), std::string::npos);
}

TEST(TechniqueNames, OldNamesGiveTheRenamedTechniqueWithANotice) {
    std::string notice;
    EXPECT_EQ(currentTechniqueName("normal-world", &notice), "normal");
    EXPECT_NE(notice.find("'normal-world' is now called 'normal'"), std::string::npos);
    notice.clear();
    EXPECT_EQ(currentTechniqueName("normal", &notice), "normal");
    EXPECT_TRUE(notice.empty());
    EXPECT_EQ(make("normal-world")->info().name, "normal");
    EXPECT_EQ(make("normal-tangent-light")->info().name, "normal-tangent-light");
}

} // namespace
} // namespace meso::render
