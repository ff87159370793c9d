#include <meso/core/job_fields.h>

#include <gtest/gtest.h>

#include <filesystem>

namespace meso {
namespace {

enum class Mode { kFast, kSlow };
enum class Tag { kA, kB, kC };

struct Sample {
    std::string input, output;
    Mode mode = Mode::kFast;
    std::vector<Tag> tags{Tag::kA};
    int count = 3;
    float scale = 0.5f;
    double exact = 0.25;
    bool strict = false;
    int border = 4; // texels, or -1: "all"
};

Result<int> parseBorder(const std::string& text) {
    if (text == "all") return -1;
    if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos)
        return std::stoi(text);
    return usageError("--border takes a texel count or 'all', not '" + text + "'");
}

std::string formatBorder(int border) { return border < 0 ? "all" : std::to_string(border); }

const NamedValues<Mode> kModes{{Mode::kFast, "fast"}, {Mode::kSlow, "slow"}};
const NamedValues<Tag> kTags{{Tag::kA, "a"}, {Tag::kB, "b"}, {Tag::kC, "c"}};

const JobField<Sample> kFields[] = {
    {"input", &Sample::input, "input file", true, true},
    {"output", &Sample::output, "output file", true, false, "-o"},
    {"mode", choiceField(&Sample::mode, kModes), "how"},
    {"tag", choiceListField(&Sample::tags, kTags), "tags"},
    {"count", &Sample::count, "how many"},
    {"scale", &Sample::scale, "how much"},
    {"exact", &Sample::exact, "how much, exactly"},
    {"strict", &Sample::strict, "refuse more"},
    {"border", textField(&Sample::border, parseBorder, formatBorder), "texels, or all"},
};

TEST(JobFields, JsonRoundTripKeepsEveryField) {
    Sample s;
    s.input = "in.png", s.output = "out.png", s.mode = Mode::kSlow, s.tags = {Tag::kB, Tag::kC};
    s.count = 7, s.scale = 1.75f, s.exact = 1.0 / 3.0, s.strict = true, s.border = -1;
    const nlohmann::json j = jobToJson(s, JobFields<Sample>(kFields));
    EXPECT_EQ(j["mode"], "slow");
    EXPECT_EQ(j["tag"], nlohmann::json::array({"b", "c"}));
    EXPECT_EQ(j["border"], "all");
    Sample back;
    ASSERT_TRUE(applyJobJson(back, j, JobFields<Sample>(kFields), "job.json", {}));
    EXPECT_EQ(back.input, "in.png");
    EXPECT_EQ(back.output, "out.png");
    EXPECT_EQ(back.mode, Mode::kSlow);
    EXPECT_EQ(back.tags, (std::vector<Tag>{Tag::kB, Tag::kC}));
    EXPECT_EQ(back.border, -1);
    EXPECT_EQ(back.count, 7);
    EXPECT_EQ(back.scale, 1.75f);
    EXPECT_EQ(back.exact, 1.0 / 3.0);
    EXPECT_TRUE(back.strict);
}

TEST(JobFields, KeysLeftOutKeepTheirValues) {
    Sample s;
    ASSERT_TRUE(applyJobJson(s, nlohmann::json{{"count", 9}}, JobFields<Sample>(kFields), "j", {}));
    EXPECT_EQ(s.count, 9);
    EXPECT_EQ(s.mode, Mode::kFast);
    EXPECT_EQ(s.tags, std::vector<Tag>{Tag::kA});
}

TEST(JobFields, OneStringStandsForAListOfOne) {
    Sample s;
    ASSERT_TRUE(applyJobJson(s, nlohmann::json{{"tag", "c"}}, JobFields<Sample>(kFields), "j", {}));
    EXPECT_EQ(s.tags, std::vector<Tag>{Tag::kC});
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
    const Status listed =
        applyJobJson(s, nlohmann::json{{"tag", {"a", "z"}}}, JobFields<Sample>(kFields), "j", {});
    ASSERT_FALSE(listed);
    EXPECT_NE(listed.error().problem.find("'z' is not one of a|b|c"), std::string::npos);
    EXPECT_EQ(s.tags, std::vector<Tag>{Tag::kA}) << "a refused list leaves the field as it was";
}

TEST(JobFields, TextFieldsParseAtTheEdge) {
    Sample s;
    ASSERT_TRUE(
        applyJobJson(s, nlohmann::json{{"border", "12"}}, JobFields<Sample>(kFields), "j", {}));
    EXPECT_EQ(s.border, 12);
    ASSERT_TRUE(
        applyJobJson(s, nlohmann::json{{"border", 7}}, JobFields<Sample>(kFields), "j", {}));
    EXPECT_EQ(s.border, 7) << "a number stands for its text";
    const Status bad =
        applyJobJson(s, nlohmann::json{{"border", "wide"}}, JobFields<Sample>(kFields), "j", {});
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().kind, ErrorKind::kUsage);
    EXPECT_EQ(bad.error().problem, "--border takes a texel count or 'all', not 'wide'");
    EXPECT_EQ(bad.error().file, "j");
    EXPECT_EQ(s.border, 7);
}

TEST(JobFields, PathsResolveAgainstTheJobFolderAndAreSavedRelativeToIt) {
    namespace fs = std::filesystem;
    Sample s;
    ASSERT_TRUE(applyJobJson(s, nlohmann::json{{"input", "maps/a.png"}, {"output", "/abs/b.png"}},
                             JobFields<Sample>(kFields), "j", fs::path("jobs/x")));
    EXPECT_EQ(s.input, (fs::path("jobs/x") / "maps/a.png").string());
    EXPECT_EQ(s.output, "/abs/b.png"); // absolute paths stay
    EXPECT_EQ(s.mode, Mode::kFast);

    const fs::path base = fs::absolute("presets");
    Sample t;
    t.input = (base / "in" / "h.png").string();
    const nlohmann::json j = jobToJson(t, JobFields<Sample>(kFields), base);
    EXPECT_EQ(j["input"], "in/h.png");
    EXPECT_EQ(j["output"], ""); // empty paths stay empty
}

} // namespace
} // namespace meso
