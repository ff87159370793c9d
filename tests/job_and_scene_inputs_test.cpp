// The job and scene files the fuzzers start from (tests/fuzz/seeds/job, seeds/scene) and any
// input they ever broke a parser with (tests/fuzz/regressions/job, /scene): each parses into a
// job or scene, or into one error naming the file, and the seeds parse.
#include "support/test_support.h"

#include <meso/jobs/bake_job.h>
#include <meso/render/scene.h>

#include <gtest/gtest.h>

#include <filesystem>

namespace meso::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs(const std::string& kind) {
    std::vector<fs::path> files;
    for (const char* folder : {"tests/fuzz/seeds/", "tests/fuzz/regressions/"}) {
        const fs::path dir = sourcePath(folder + kind);
        if (fs::is_directory(dir))
            for (const fs::directory_entry& e : fs::directory_iterator(dir))
                files.push_back(e.path());
    }
    return files;
}

TEST(JobAndSceneInputs, BakeJobFilesParseOrNameTheirProblem) {
    size_t parsed = 0;
    for (const fs::path& file : inputs("job")) {
        SCOPED_TRACE(file.string());
        BakeJob job;
        const Status s = readJobFile(job, file.string(), bakeJobFields());
        if (!s) {
            EXPECT_EQ(s.error().file, file.string());
            continue;
        }
        EXPECT_TRUE(validateBakeJob(job, file.string()));
        EXPECT_TRUE(bakeGroupSpecs(job, file.string()));
        ++parsed;
    }
    EXPECT_GE(parsed, 3u); // the seeds
}

TEST(JobAndSceneInputs, SceneFilesParseOrNameTheirProblem) {
    size_t parsed = 0;
    for (const fs::path& file : inputs("scene")) {
        SCOPED_TRACE(file.string());
        Result<render::SceneDescription> scene = render::readSceneFile(file.string());
        if (!scene) {
            EXPECT_EQ(scene.error().file, file.string());
            continue;
        }
        ++parsed;
    }
    EXPECT_GE(parsed, 2u);
    Result<render::SceneDescription> pom =
        render::readSceneFile(sourcePath("tests/fuzz/seeds/scene/pom_sphere.json"));
    ASSERT_TRUE(pom.ok());
    EXPECT_EQ(pom->technique, "pom");
    EXPECT_EQ(pom->width, 640);
    EXPECT_EQ(pom->parameters.at("steps"), 32.0f);
}

} // namespace
} // namespace meso::test
