// The job tables: every job's JSON form round-trips, keys are the long flags' spelling, names
// outside a field's choices and text a field cannot parse are refused where the job is read,
// and typed values save under the names they were given by.
#include <meso/jobs/bake_job.h>
#include <meso/jobs/convert_job.h>
#include <meso/jobs/height_to_normal_job.h>
#include <meso/jobs/job_registry.h>
#include <meso/jobs/mips_job.h>
#include <meso/jobs/normal_to_height_job.h>
#include <meso/jobs/option_names.h>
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
    // Each default is one of its field's names (a value without a name would save as "").
    for (const JobField<Job>& f : fields) {
        const auto* text = std::get_if<TextMember<Job>>(&f.member);
        if (!text || text->choices.empty()) continue;
        for (const std::string& v : text->format(Job{})) {
            EXPECT_NE(std::find(text->choices.begin(), text->choices.end(), v), text->choices.end())
                << f.key << " = '" << v << "'";
        }
    }
}

TEST(Jobs, EveryJobRoundTripsThroughJson) {
    expectRoundTrip(bakeJobFields());
    expectRoundTrip(heightToNormalJobFields());
    expectRoundTrip(normalToHeightJobFields());
    expectRoundTrip(convertJobFields());
    expectRoundTrip(mipsJobFields());
    expectRoundTrip(tangentsJobFields());
}

TEST(Jobs, NamesOutsideTheChoicesAreRefusedWhereTheJobIsRead) {
    HeightToNormalJob h2n;
    const Status s = applyJobJson(h2n, nlohmann::json{{"filter", "prewitt"}},
                                  heightToNormalJobFields(), "job.json", {});
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().kind, ErrorKind::kUsage);
    EXPECT_EQ(s.error().file, "job.json");
    EXPECT_NE(s.error().problem.find("'prewitt' is not one of central|sobel|scharr"),
              std::string::npos)
        << s.error().problem;
    EXPECT_EQ(h2n.filter, DerivativeFilter::kCentral);

    // A manifest's job, through the registry.
    const JobKind* convert = findJobKind("convert");
    ASSERT_NE(convert, nullptr);
    const nlohmann::json job = {{"input", "n.png"}, {"output", "o.png"}, {"encoding", "bc9"}};
    Result<BatchJob> prepared = convert->prepare(job, "manifest.json", ".");
    ASSERT_FALSE(prepared.ok());
    EXPECT_EQ(prepared.error().kind, ErrorKind::kUsage);
    EXPECT_NE(prepared.error().problem.find("option 'encoding': 'bc9' is not one of"),
              std::string::npos)
        << prepared.error().problem;

    // Typed values round-trip by name: "auto" and "same" stand for unset optionals.
    ConvertJob typed;
    ASSERT_TRUE(applyJobJson(
        typed,
        nlohmann::json{{"y", "dx"}, {"input-y", "auto"}, {"format", "bc7"}, {"space", "tangent"}},
        convertJobFields(), "job.json", {}));
    EXPECT_EQ(typed.y, GreenConvention::kDirectX);
    EXPECT_FALSE(typed.inputY.has_value());
    EXPECT_EQ(typed.format, BlockFormat::kBc7);
    EXPECT_EQ(typed.space, MapSpace::kTangent);
    const nlohmann::json saved = jobToJson(typed, convertJobFields());
    EXPECT_EQ(saved["y"], "dx");
    EXPECT_EQ(saved["input-y"], "auto");
    EXPECT_EQ(saved["encoding"], "same");
    EXPECT_EQ(saved["space"], "tangent");
}

TEST(Jobs, BakeOptionsGivenAsTextAreParsedOnce) {
    BakeJob bake;
    ASSERT_TRUE(applyJobJson(bake,
                             nlohmann::json{{"padding", "full"},
                                            {"memory-limit", "1.5G"},
                                            {"pack", {"orm=ao,roughness,metallic"}},
                                            {"preset", "unity-urp"},
                                            {"map", {"normal", "ao"}}},
                             bakeJobFields(), "job.json", {}));
    EXPECT_EQ(bake.padding, -1);
    EXPECT_EQ(bake.memoryLimit, uint64_t(1536) << 20);
    ASSERT_EQ(bake.packs.size(), 1u);
    EXPECT_EQ(bake.packs[0].name, "orm");
    ASSERT_EQ(bake.packs[0].channels.size(), 3u);
    EXPECT_EQ(bake.packs[0].channels[1].map, BakeMap::kRoughness);
    EXPECT_EQ(bake.preset, findEnginePreset("unity-urp"));
    EXPECT_EQ(bake.maps, (std::vector<BakeMap>{BakeMap::kNormal, BakeMap::kAmbientOcclusion}));
    const nlohmann::json saved = jobToJson(bake, bakeJobFields());
    EXPECT_EQ(saved["padding"], "full");
    EXPECT_EQ(saved["memory-limit"], "1536M");
    EXPECT_EQ(saved["pack"], nlohmann::json::array({"orm=ao,roughness,metallic"}));
    EXPECT_EQ(saved["preset"], "unity-urp");

    const std::pair<const char*, const char*> bad[] = {
        {"padding", "wide"}, {"memory-limit", "lots"}, {"pack", "orm"}, {"preset", "quake"}};
    for (const auto& [key, value] : bad) {
        BakeJob b;
        const Status s =
            applyJobJson(b, nlohmann::json{{key, value}}, bakeJobFields(), "job.json", {});
        ASSERT_FALSE(s) << key;
        EXPECT_EQ(s.error().kind, ErrorKind::kUsage);
        EXPECT_NE(s.error().problem.find(key), std::string::npos) << s.error().problem;
        EXPECT_EQ(s.error().file, "job.json");
    }
}

TEST(Jobs, ValuesOutsideTheirRangeAreUsageErrors) {
    MipsJob mips;
    mips.input = "n.png", mips.output = "m.exr", mips.lobes = 9;
    Result<JobResult> r = runMipsJob(mips);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind, ErrorKind::kUsage);
    EXPECT_NE(r.error().problem.find("--lobes takes 1 to 4"), std::string::npos);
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
