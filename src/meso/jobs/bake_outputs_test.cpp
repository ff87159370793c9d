// Packed files and engine presets: what --pack and --preset parse, name and compose.
#include <meso/jobs/bake_job.h>
#include <meso/bake/bake_outputs.h>

#include <gtest/gtest.h>

namespace meso {
namespace {

TEST(BakePack, ParsesMapsChannelsInversesAndConstants) {
    Result<PackSpec> orm = parsePackSpec("orm=ao,roughness,metallic");
    ASSERT_TRUE(orm.ok());
    EXPECT_EQ(orm->name, "orm");
    ASSERT_EQ(orm->channels.size(), 3u);
    EXPECT_EQ(orm->channels[0].map, BakeMap::kAmbientOcclusion);
    EXPECT_EQ(orm->channels[2].map, BakeMap::kMetallic);
    EXPECT_FALSE(orm->srgb);
    Result<PackSpec> mask = parsePackSpec("mask = metallic, ao, 0.5, 1-roughness");
    ASSERT_TRUE(mask.ok());
    EXPECT_FALSE(mask->channels[2].map.has_value());
    EXPECT_EQ(mask->channels[2].constant, 0.5f);
    EXPECT_TRUE(mask->channels[3].inverted);
    EXPECT_EQ(toString(mask->channels[3]), "1-roughness");
    Result<PackSpec> color = parsePackSpec("bc=base-color.r,base-color.g,base-color.b,opacity");
    ASSERT_TRUE(color.ok());
    EXPECT_TRUE(color->srgb);
    EXPECT_EQ(color->channels[1].channel, 1);
    // A colour map's channels out of order are data.
    EXPECT_FALSE(parsePackSpec("x=base-color.g,base-color.r,base-color.b")->srgb);
    EXPECT_EQ(parsePackSpec("n=normal.x,normal.y")->channels[1].channel, 1);
}

TEST(BakePack, BadSpecsAreUsageErrorsNamingTheProblem) {
    const std::pair<const char*, const char*> bad[] = {
        {"orm", "NAME=R,G,B"},        {"=ao", "file-name word"},
        {"a/b=ao", "file-name word"}, {"p=ao,ao,ao,ao,ao", "1 to 4 channels"},
        {"p=", "1 to 4 channels"},    {"p=gloss", "'gloss' is not a map"},
        {"p=base-color", "name one"}, {"p=roughness.g", "no channel 'g'"},
        {"p=1.5", "outside [0, 1]"},
    };
    for (const auto& [text, words] : bad) {
        Result<PackSpec> r = parsePackSpec(text, "job.json");
        ASSERT_FALSE(r.ok()) << text;
        EXPECT_EQ(r.error().kind, ErrorKind::kUsage) << text;
        EXPECT_NE(r.error().message().find(words), std::string::npos) << r.error().message();
        EXPECT_NE(r.error().message().find("job.json"), std::string::npos) << text;
    }
}

TEST(BakePack, ComposesClampedChannels) {
    Image ao(2, 1, 1), base(2, 1, 3);
    ao.at(0, 0, 0) = 0.25f, ao.at(1, 0, 0) = 1.5f; // clamped to 1
    for (int c = 0; c < 3; ++c) base.at(0, 0, c) = 0.1f * float(c + 1), base.at(1, 0, c) = 0.9f;
    const PackSpec pack = *parsePackSpec("p=1-ao,base-color.b,0.5");
    const Image out = composePackedImage(pack, 2, 1, [&](BakeMap m) -> const Image& {
        return m == BakeMap::kAmbientOcclusion ? ao : base;
    });
    ASSERT_EQ(out.channels(), 3);
    EXPECT_FLOAT_EQ(out.at(0, 0, 0), 0.75f);
    EXPECT_FLOAT_EQ(out.at(1, 0, 0), 0.0f);
    EXPECT_FLOAT_EQ(out.at(0, 0, 1), 0.3f);
    EXPECT_FLOAT_EQ(out.at(1, 0, 2), 0.5f);
}

TEST(BakePreset, NamesTheEnginesFilesAndConventions) {
    BakeJob job;
    job.high = "high.glb", job.low = "low.obj", job.output = "out/crate.png";
    job.preset = findEnginePreset("unreal");
    std::vector<std::string> paths;
    for (const BakeFile& f : bakeJobFiles(job)) paths.push_back(f.path);
    EXPECT_EQ(paths, (std::vector<std::string>{"out/T_crate_BC.png", "out/T_crate_N.png",
                                               "out/T_crate_ORM.png", "out/T_crate_E.png"}));
    EXPECT_EQ(bakeJobGreen(job), GreenConvention::kDirectX);
    EXPECT_TRUE(bakeJobGltfPath(job).empty());
    // The default --map normal is the preset's own normal map, written once; the packs' maps
    // are baked.
    const std::vector<BakeMap> maps = bakeJobMaps(job);
    for (BakeMap m : {BakeMap::kNormal, BakeMap::kBaseColor, BakeMap::kAmbientOcclusion,
                      BakeMap::kRoughness, BakeMap::kMetallic, BakeMap::kEmissive})
        EXPECT_NE(std::find(maps.begin(), maps.end(), m), maps.end()) << toString(m);
    EXPECT_EQ(std::count(maps.begin(), maps.end(), BakeMap::kNormal), 1);
    EXPECT_TRUE(validateBakeJob(job).ok());

    job.preset = findEnginePreset("gltf");
    EXPECT_EQ(bakeJobGreen(job), GreenConvention::kOpenGl);
    EXPECT_EQ(bakeJobGltfPath(job), "out/crate.gltf");
    job.y = GreenConvention::kDirectX; // glTF's normal maps are OpenGL's
    EXPECT_FALSE(validateBakeJob(job).ok());
    job.y = GreenConvention::kOpenGl;
    EXPECT_TRUE(validateBakeJob(job).ok());

    // Without a preset: one map is the output itself; a pack adds suffixed names.
    BakeJob plain;
    plain.high = "h.obj", plain.low = "l.obj", plain.output = "n.png";
    EXPECT_EQ(bakeOutputPath(plain, BakeMap::kNormal), "n.png");
    plain.packs = {*parsePackSpec("orm=ao,roughness,metallic")};
    EXPECT_EQ(bakeOutputPath(plain, BakeMap::kNormal), "n_normal.png");
    EXPECT_EQ(bakeJobFiles(plain).back().path, "n_orm.png");
    EXPECT_EQ(bakeTilePath("n_orm.png", 1002), "n_orm.1002.png");
    plain.packs = {*parsePackSpec("normal=ao")}; // the same name as the normal map's file
    EXPECT_FALSE(validateBakeJob(plain).ok());
}

} // namespace
} // namespace meso
