// End-to-end tests of `meso mips`: outputs, layouts and the bad-input cases.
#include "support/test_support.h"

#include <meso/io/image/image_io.h>
#include <meso/io/texture/mip_chain_io.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace meso::test {

namespace {

// A 16 × 12 tangent-space normal map of bumps; `offSphereRows` rows at half length.
std::string writeNormalMap(const ScratchDir& dir, const std::string& name, int offSphereRows = 0,
                           int channels = 3) {
    Image map(16, 12, channels);
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 16; ++x) {
            const float sx = 0.4f * std::sin(float(x)), sy = 0.3f * std::cos(float(y) * 1.7f);
            const float length = std::sqrt(sx * sx + sy * sy + 1),
                        scale = y < offSphereRows ? 0.5f : 1;
            const float v[3] = {sx / length, sy / length, 1 / length};
            for (int c = 0; c < channels; ++c) map.at(x, y, c) = 0.5f + 0.5f * scale * v[c];
        }
    const std::string path = dir / name;
    ImageWriteOptions options;
    options.bits = 16;
    EXPECT_TRUE(writeImage(path, map, options).ok());
    return path;
}

} // namespace

TEST(MipsCommand, VmfLobesGoToOneExrEachWithEveryLevel) {
    ScratchDir dir("mips-vmf");
    const std::string in = writeNormalMap(dir, "n.png");
    const CommandResult r =
        runMeso("mips '" + in + "' -o '" + dir / "v.exr" + "' --method vmf --lobes 2");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(listFiles(dir.path()), "n.png v.exr v_lobe1.exr");
    const Result<std::vector<Image>> levels = readMipLevels(dir / "v_lobe1.exr");
    ASSERT_TRUE(levels.ok());
    EXPECT_EQ(levels->size(), 5u); // 16x12, 8x6, 4x3, 2x1, 1x1
    EXPECT_EQ((*levels)[0].channels(), 4);
}

TEST(MipsCommand, PngGetsOneFilePerLevelAndARoughnessChain) {
    ScratchDir dir("mips-png");
    const std::string in = writeNormalMap(dir, "n.png");
    const CommandResult r = runMeso("mips '" + in + "' -o '" + dir / "t.png" +
                                    "' --method toksvig --roughness '" + dir / "r.exr" + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(listFiles(dir.path()),
              "n.png r.exr t_mip0.png t_mip1.png t_mip2.png t_mip3.png t_mip4.png");
    const Result<std::vector<Image>> roughness = readMipLevels(dir / "r.exr");
    ASSERT_TRUE(roughness.ok());
    EXPECT_NEAR((*roughness)[0].at(3, 3, 0), 0.0f, 1e-3f); // one normal per texel: no spread
    EXPECT_GT((*roughness)[4].at(0, 0, 0), 0.2f);          // the whole map: bumps' spread
}

TEST(MipsCommand, LeanWritesTwoMomentTextures) {
    ScratchDir dir("mips-lean");
    const std::string in = writeNormalMap(dir, "n.png");
    const CommandResult r = runMeso("mips '" + in + "' -o '" + dir / "l.tif" + "' --method lean");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(listFiles(dir.path()), "l.tif l_moments_xy.tif n.png");
}

TEST(MipsCommand, LeanIntoPngIsRefusedAndWritesNothing) {
    ScratchDir dir("mips-lean-png");
    const std::string in = writeNormalMap(dir, "n.png");
    const CommandResult r = runMeso("mips '" + in + "' -o '" + dir / "l.png" + "' --method lean");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("error: lean (slope moments) holds signed"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("l.png'"), std::string::npos);
    EXPECT_EQ(listFiles(dir.path()), "n.png");
}

TEST(MipsCommand, VmfIntoThreeChannelHdrIsRefused) {
    ScratchDir dir("mips-vmf-hdr");
    const std::string in = writeNormalMap(dir, "n.png");
    const CommandResult r = runMeso("mips '" + in + "' -o '" + dir / "v.hdr" + "' --method vmf");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("needs 4 channels; Radiance HDR holds exactly 3"), std::string::npos)
        << r.err;
    EXPECT_EQ(listFiles(dir.path()), "n.png");
}

TEST(MipsCommand, LobesWithoutVmfIsAUsageError) {
    ScratchDir dir("mips-lobes");
    const std::string in = writeNormalMap(dir, "n.png");
    const CommandResult r = runMeso("mips '" + in + "' -o '" + dir / "b.exr" + "' --lobes 2");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--lobes applies to --method vmf only"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(dir.path()), "n.png");
}

TEST(MipsCommand, FiveLobesIsOutOfRange) {
    ScratchDir dir("mips-five");
    const std::string in = writeNormalMap(dir, "n.png");
    const CommandResult r =
        runMeso("mips '" + in + "' -o '" + dir / "v.exr" + "' --method vmf --lobes 5");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(listFiles(dir.path()), "n.png");
}

TEST(MipsCommand, UnknownMethodSuggestsTheNearest) {
    const CommandResult r = runMeso("mips in.png -o out.exr --method toksvik");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("did you mean 'toksvig'?"), std::string::npos) << r.err;
}

TEST(MipsCommand, MissingInputIsAnInputError) {
    ScratchDir dir("mips-missing");
    const CommandResult r = runMeso("mips '" + dir / "nope.png" + "' -o '" + dir / "o.exr" + "'");
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("error: file not found '"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(dir.path()), "");
}

TEST(MipsCommand, OneChannelImageIsNotANormalMap) {
    ScratchDir dir("mips-gray");
    const CommandResult r = runMeso("mips '" + sourcePath("data/sample/bricks_height.png") +
                                    "' -o '" + dir / "o.exr" + "'");
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("a normal map needs at least two"), std::string::npos) << r.err;
    EXPECT_EQ(listFiles(dir.path()), "");
}

TEST(MipsCommand, RefusesToOverwriteItsInput) {
    ScratchDir dir("mips-overwrite");
    const std::string in = writeNormalMap(dir, "n.exr");
    const CommandResult r = runMeso("mips '" + in + "' -o '" + in + "'");
    EXPECT_EQ(r.exitCode, 4);
    EXPECT_NE(r.err.find("refusing to overwrite an input file"), std::string::npos) << r.err;
    const Result<std::vector<Image>> levels = readMipLevels(in);
    ASSERT_TRUE(levels.ok());
    EXPECT_EQ(levels->size(), 1u); // still the original single-level file
}

TEST(MipsCommand, WarnsWithTheShareOfTexelsOffTheUnitSphere) {
    ScratchDir dir("mips-offsphere");
    const std::string in = writeNormalMap(dir, "n.png", 3); // 3 of 12 rows
    const CommandResult r = runMeso("mips '" + in + "' -o '" + dir / "b.exr" + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(
        r.err.find("warning: '" + in + "': 25.0% of texels (48 of 192) are off the unit sphere"),
        std::string::npos)
        << r.err;
    const Result<std::vector<Image>> levels = readMipLevels(dir / "b.exr");
    ASSERT_TRUE(levels.ok());
    const float* p = (*levels)[0].pixel(5, 0);
    const float x = 2 * p[0] - 1, y = 2 * p[1] - 1, z = 2 * p[2] - 1;
    EXPECT_NEAR(std::sqrt(x * x + y * y + z * z), 1.0f, 1e-5f); // renormalized
}

TEST(MipsCommand, TwoChannelMapsAreAccepted) {
    ScratchDir dir("mips-rg");
    const std::string in = writeNormalMap(dir, "n.tif", 0, 2);
    const CommandResult r =
        runMeso("mips '" + in + "' -o '" + dir / "b.exr" + "' --method toksvig");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err.find("off the unit sphere"), std::string::npos) << r.err;
}

// A 64 × 64 checker of black and white sRGB texels (8-bit PNG, codes 0 and 255).
std::string writeSrgbChecker(const ScratchDir& dir, const std::string& name) {
    Image checker(64, 64, 3);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 3; ++c) checker.at(x, y, c) = float(((x / 2) + (y / 2)) % 2);
    const std::string path = dir / name;
    ImageWriteOptions options;
    options.space = ColorSpace::kSrgb;
    EXPECT_TRUE(writeImage(path, checker, options).ok());
    return path;
}

double meanLinearLuminance(const Image& srgbCodes) {
    double sum = 0;
    for (int y = 0; y < srgbCodes.height(); ++y)
        for (int x = 0; x < srgbCodes.width(); ++x) sum += srgbToLinear(srgbCodes.at(x, y, 1));
    return sum / double(srgbCodes.pixelCount());
}

TEST(MipsCommand, ColourIsFilteredInLinearLightAtEveryLevel) {
    ScratchDir dir("mips-colour");
    const std::string in = writeSrgbChecker(dir, "albedo.png");
    CommandResult r = runMeso("mips '" + in + "' -o '" + dir / "c.png" + "' --content color");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("7 levels (64x64 .. 1x1), colour in linear light"), std::string::npos)
        << r.out;
    for (int l = 0; l < 7; ++l) {
        const Result<LoadedImage> level = readImage(dir / ("c_mip" + std::to_string(l) + ".png"));
        ASSERT_TRUE(level.ok()) << l;
        EXPECT_NEAR(meanLinearLuminance(level->image), 0.5, 0.005) << "level " << l;
    }
    // The same checker as data: its codes are averaged, and the light it stands for darkens
    // to sRGB 0.5, a linear 0.21.
    r = runMeso("mips '" + in + "' -o '" + dir / "d.png" + "' --content data");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Result<LoadedImage> last = readImage(dir / "d_mip6.png");
    ASSERT_TRUE(last.ok());
    EXPECT_NEAR(meanLinearLuminance(last->image), 0.214, 0.01);
}

TEST(MipsCommand, CutOutChainKeepsCoverageInOneKtx2) {
    ScratchDir dir("mips-cutout");
    // Leaves: 1-texel dots on a quarter of the texels, alpha 0.5 to 1, none elsewhere. Box
    // filtering turns them into alphas of 0.125 to 0.25, which an alpha test at 0.5 drops.
    Image leaves(32, 32, 4);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            uint32_t h = uint32_t(x) * 73856093u ^ uint32_t(y) * 19349663u;
            h = (h ^ (h >> 13)) * 0x5bd1e995u;
            leaves.at(x, y, 1) = 0.6f;
            leaves.at(x, y, 3) = x % 2 == 0 && y % 2 == 0 ? 0.5f + float(h >> 24) / 510.0f : 0.0f;
        }
    const std::string in = dir / "leaves.png";
    ASSERT_TRUE(writeImage(in, leaves, {}).ok());
    const auto coveredAtLevel1 = [&](const std::string& out, const std::string& flags) {
        const CommandResult r =
            runMeso("mips '" + in + "' -o '" + dir / out + "' --content color " + flags);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        const Result<std::vector<Image>> levels = readMipLevels(dir / out);
        EXPECT_TRUE(levels.ok() && levels->size() == 6u);
        int covered = 0;
        if (levels.ok())
            for (int y = 0; y < 16; ++y)
                for (int x = 0; x < 16; ++x) covered += (*levels)[1].at(x, y, 3) >= 0.5f;
        return covered;
    };
    EXPECT_EQ(coveredAtLevel1("box.ktx2", "--format bc7"), 0);
    // Kept: a quarter of level 1's 256 texels pass again (equal alphas move together, and BC7
    // moves alpha by a code or two, hence the margin).
    EXPECT_NEAR(coveredAtLevel1("kept.ktx2", "--format bc7 --alpha-cutoff 0.5"), 64, 10);
    EXPECT_NEAR(coveredAtLevel1("kept.exr", "--alpha-cutoff 0.5"), 64, 6);
}

TEST(MipsCommand, ValueChainOptionsAreRefusedWhereTheyDoNotApply) {
    ScratchDir dir("mips-value-usage");
    const std::string normals = writeNormalMap(dir, "n.png");
    CommandResult r = runMeso("mips '" + normals + "' -o '" + dir / "x.png" + "' --filter lanczos");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("apply to --content color and data"), std::string::npos) << r.err;
    const std::string albedo = writeSrgbChecker(dir, "a.png");
    r = runMeso("mips '" + albedo + "' -o '" + dir / "y.png" +
                "' --content color --alpha-cutoff 0.5");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--alpha-cutoff needs alpha"), std::string::npos) << r.err;
    r = runMeso("mips '" + albedo + "' -o '" + dir / "y.dds" + "' --content color --format bc5");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("bc5 holds tangent-space normal maps"), std::string::npos) << r.err;
    r = runMeso("mips '" + albedo + "' -o '" + dir / "y.png" + "' --content data --method vmf");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(listFiles(dir.path()), "a.png n.png");
}

} // namespace meso::test
