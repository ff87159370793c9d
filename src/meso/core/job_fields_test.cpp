#include <meso/core/job_fields.h>

#include <gtest/gtest.h>

#include <filesystem>

namespace meso {
namespace {

struct Sample {
    std::string input, output, mode = "fast";
    std::vector<std::string> tags{"a"};
    int count = 3;
    float scale = 0.5f;
    double exact = 0.25;
    bool strict = false;
};

const JobField<Sample> kFields[] = {
    {"input", &Sample::input, "input file", {}, true, true},
    {"output", &Sample::output, "output file", {}, true, false, "-o"},
    {"mode", &Sample::mode, "how", {"fast", "slow"}},
    {"tag", &Sample::tags, "tags", {"a", "b", "c"}},
    {"count", &Sample::count, "how many"},
    {"scale", &Sample::scale, "how much"},
    {"exact", &Sample::exact, "how much, exactly"},
    {"strict", &Sample::strict, "refuse more"},
};

TEST(JobFields, JsonRoundTripKeepsEveryField) {
    Sample s;
    s.input = "in.png", s.output = "out.png", s.mode = "slow", s.tags = {"b", "c"};
    s.count = 7, s.scale = 1.75f, s.exact = 1.0 / 3.0, s.strict = true;
    const nlohmann::json j = jobToJson(s, JobFields<Sample>(kFields));
    EXPECT_EQ(j["mode"], "slow");
    EXPECT_EQ(j["tag"], nlohmann::json::array({"b", "c"}));
    Sample back;
    ASSERT_TRUE(applyJobJson(back, j, JobFields<Sample>(kFields), "job.json", {}));
    EXPECT_EQ(back.input, "in.png");
    EXPECT_EQ(back.output, "out.png");
    EXPECT_EQ(back.mode, "slow");
    EXPECT_EQ(back.tags, (std::vector<std::string>{"b", "c"}));
    EXPECT_EQ(back.count, 7);
    EXPECT_EQ(back.scale, 1.75f);
    EXPECT_EQ(back.exact, 1.0 / 3.0);
    EXPECT_TRUE(back.strict);
}

TEST(JobFields, KeysLeftOutKeepTheirValues) {
    Sample s;
    ASSERT_TRUE(applyJobJson(s, nlohmann::json{{"count", 9}}, JobFields<Sample>(kFields), "j", {}));
    EXPECT_EQ(s.count, 9);
    EXPECT_EQ(s.mode, "fast");
    EXPECT_EQ(s.tags, std::vector<std::string>{"a"});
}

TEST(JobFields, OneStringStandsForAListOfOne) {
    Sample s;
    ASSERT_TRUE(applyJobJson(s, nlohmann::json{{"tag", "c"}}, JobFields<Sample>(kFields), "j", {}));
    EXPECT_EQ(s.tags, std::vector<std::string>{"c"});
}

TEST(JobFields, UnknownKeyIsAUsageErrorWithTheNearestKey) {
    Sample s;
    const Status st =
        applyJobJson(s, nlohmann::json{{"cuont", 2}}, JobFields<Sample>(kFields), "job.json", {});
    ASSERT_FALSE(st);
    EXPECT_EQ(st.error().kind, ErrorKind::kUsage);
    EXPECT_EQ(st.error().file, "job.json");
    EXPECT_NE(st.error().problem.find("unknown option 'cuont'; did you mean 'count'?"),
              std::string::npos)
        << st.error().problem;
}

TEST(JobFields, IgnoredKeysAreSkipped) {
    Sample s;
    const std::string ignored[] = {"command"};
    EXPECT_TRUE(applyJobJson(s, nlohmann::json{{"command", "bake"}, {"count", 1}},
                             JobFields<Sample>(kFields), "j", {}, ignored));
    EXPECT_EQ(s.count, 1);
}

TEST(JobFields, WrongTypesAreUsageErrors) {
    const nlohmann::json bad[] = {{{"count", 1.5}},   {{"count", "3"}}, {{"strict", 1}},
                                  {{"scale", "big"}}, {{"mode", 2}},    {{"tag", {1, 2}}}};
    for (const nlohmann::json& j : bad) {
        Sample s;
        const Status st = applyJobJson(s, j, JobFields<Sample>(kFields), "job.json", {});
        ASSERT_FALSE(st) << j.dump();
        EXPECT_EQ(st.error().kind, ErrorKind::kUsage);
        EXPECT_NE(st.error().problem.find("takes"), std::string::npos) << st.error().problem;
    }
    Sample s;
    EXPECT_FALSE(applyJobJson(s, nlohmann::json::array(), JobFields<Sample>(kFields), "j", {}));
}

TEST(JobFields, ChoicesAreChecked) {
    Sample s;
    const Status st =
        applyJobJson(s, nlohmann::json{{"mode", "slwo"}}, JobFields<Sample>(kFields), "j", {});
    ASSERT_FALSE(st);
    EXPECT_NE(st.error().problem.find("'slwo' is not one of fast|slow; did you mean 'slow'?"),
              std::string::npos)
        << st.error().problem;
    s.tags = {"a", "z"};
    const Status built = checkJobChoices(s, JobFields<Sample>(kFields));
    ASSERT_FALSE(built);
    EXPECT_NE(built.error().problem.find("'z'"), std::string::npos);
    s.tags = {"a"};
    EXPECT_TRUE(checkJobChoices(s, JobFields<Sample>(kFields)));
}

TEST(JobFields, PathsResolveAgainstTheJobFolderAndAreSavedRelativeToIt) {
    namespace fs = std::filesystem;
    Sample s;
    ASSERT_TRUE(applyJobJson(s, nlohmann::json{{"input", "maps/a.png"}, {"output", "/abs/b.png"}},
                             JobFields<Sample>(kFields), "j", fs::path("jobs/x")));
    EXPECT_EQ(s.input, (fs::path("jobs/x") / "maps/a.png").string());
    EXPECT_EQ(s.output, "/abs/b.png"); // absolute paths stay
    EXPECT_EQ(s.mode, "fast");         // not a path

    const fs::path base = fs::absolute("presets");
    Sample t;
    t.input = (base / "in" / "h.png").string();
    const nlohmann::json j = jobToJson(t, JobFields<Sample>(kFields), base);
    EXPECT_EQ(j["input"], "in/h.png");
    EXPECT_EQ(j["output"], ""); // empty paths stay empty
}

} // namespace
} // namespace meso
