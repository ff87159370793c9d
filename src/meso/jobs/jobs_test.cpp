// The job tables: every job's JSON form round-trips, keys are the long flags' spelling, and a job
// built in code with a value outside its choices is refused before any file is touched.
#include <meso/jobs/bake_job.h>
#include <meso/jobs/convert_job.h>
#include <meso/jobs/height_to_normal_job.h>
#include <meso/jobs/job_registry.h>
#include <meso/jobs/mips_job.h>
#include <meso/jobs/normal_to_height_job.h>
#include <meso/jobs/tangents_job.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>

namespace meso {
namespace {

template <class Job>
void expectRoundTrip(JobFields<Job> fields) {
    const nlohmann::json defaults = jobToJson(Job{}, fields);
    Job back;
    ASSERT_TRUE(applyJobJson(back, defaults, fields, "job.json", {}));
    EXPECT_EQ(jobToJson(back, fields), defaults);
    const std::regex flagSpelling("[a-z][a-z0-9]*(-[a-z0-9]+)*");
    for (const JobField<Job>& f : fields)
        EXPECT_TRUE(std::regex_match(f.key, flagSpelling)) << f.key;
    EXPECT_TRUE(checkJobChoices(Job{}, fields)) << "the defaults are valid choices";
}

TEST(Jobs, EveryJobRoundTripsThroughJson) {
    expectRoundTrip(bakeJobFields());
    expectRoundTrip(heightToNormalJobFields());
    expectRoundTrip(normalToHeightJobFields());
    expectRoundTrip(convertJobFields());
    expectRoundTrip(mipsJobFields());
    expectRoundTrip(tangentsJobFields());
}

TEST(Jobs, ValuesOutsideTheChoicesAreUsageErrors) {
    HeightToNormalJob h2n;
    h2n.input = "h.png", h2n.output = "n.png", h2n.filter = "prewitt";
    Result<JobResult> r = runHeightToNormalJob(h2n);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind, ErrorKind::kUsage);
    EXPECT_NE(r.error().problem.find("'prewitt' is not one of central|sobel|scharr"),
              std::string::npos);

    ConvertJob convert;
    convert.input = "n.png", convert.output = "o.png", convert.encoding = "bc9";
    r = runConvertJob(convert);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind, ErrorKind::kUsage);

    MipsJob mips;
    mips.input = "n.png", mips.output = "m.exr", mips.lobes = 9;
    r = runMipsJob(mips);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind, ErrorKind::kUsage);
}

TEST(Jobs, MissingInputOrOutputIsAUsageError) {
    Result<JobResult> r = runTangentsJob(TangentsJob{});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind, ErrorKind::kUsage);
    r = runNormalToHeightJob(NormalToHeightJob{});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind, ErrorKind::kUsage);
}

TEST(JobRegistry, EveryJobByNameWithItsFieldsAndChecks) {
    // The registry names each job once, with its field table's keys, and prepares a manifest
    // job of each from its JSON; values a job's own checks refuse stop the manifest there.
    std::vector<std::string> names;
    for (const JobKind& kind : jobRegistry()) {
        names.push_back(kind.name);
        EXPECT_GT(std::string(kind.summary).size(), 20u) << kind.name;
        EXPECT_EQ(findJobKind(kind.name), &kind);
    }
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"bake", "convert", "height2normal", "mips",
                                               "normal2height", "tangents"}));
    const JobKind* bake = findJobKind("bake");
    ASSERT_NE(bake, nullptr);
    ASSERT_EQ(bake->fields.size(), bakeJobFields().size());
    for (size_t i = 0; i < bake->fields.size(); ++i)
        EXPECT_EQ(bake->fields[i].first, bakeJobFields()[i].key);
    Result<BatchJob> ok = bake->prepare(
        {{"high", "h.obj"}, {"low", "l.obj"}, {"output", "o.png"}, {"preset", "godot"}}, "m.json",
        "/assets");
    ASSERT_TRUE(ok.ok()) << ok.error().message();
    EXPECT_EQ(ok->command, "bake");
    EXPECT_EQ(ok->options["preset"], "godot");
    EXPECT_EQ(ok->inputs, (std::vector<std::string>{"/assets/h.obj", "/assets/l.obj"}));
    Result<BatchJob> bad = bake->prepare(
        {{"high", "h.obj"}, {"low", "l.obj"}, {"output", "o.png"}, {"samples", 3}}, "m.json", "/");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message().find("--samples 3 is not a square"), std::string::npos)
        << bad.error().message();
    EXPECT_EQ(findJobKind("blur"), nullptr);
    EXPECT_STREQ(jobSummary("blur"), "");
}

} // namespace
} // namespace meso
