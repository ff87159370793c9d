// The job tables: every job's JSON form round-trips, keys are the long flags' spelling, and a job
// built in code with a value outside its choices is refused before any file is touched.
#include <meso/bake/bake_job.h>
#include <meso/jobs/convert_job.h>
#include <meso/jobs/height_to_normal_job.h>
#include <meso/jobs/mips_job.h>
#include <meso/jobs/normal_to_height_job.h>
#include <meso/jobs/tangents_job.h>

#include <gtest/gtest.h>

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
    EXPECT_EQ(r.error().code, ExitCode::kUsage);
    EXPECT_NE(r.error().problem.find("'prewitt' is not one of central|sobel|scharr"),
              std::string::npos);

    ConvertJob convert;
    convert.input = "n.png", convert.output = "o.png", convert.encoding = "bc9";
    r = runConvertJob(convert);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ExitCode::kUsage);

    MipsJob mips;
    mips.input = "n.png", mips.output = "m.exr", mips.lobes = 9;
    r = runMipsJob(mips);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ExitCode::kUsage);
}

TEST(Jobs, MissingInputOrOutputIsAUsageError) {
    Result<JobResult> r = runTangentsJob(TangentsJob{});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ExitCode::kUsage);
    r = runNormalToHeightJob(NormalToHeightJob{});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ExitCode::kUsage);
}

} // namespace
} // namespace meso
