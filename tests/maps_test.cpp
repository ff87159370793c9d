// End-to-end tests of height2normal, normal2height and convert: outputs, conventions, and the
// bad-input cases (message, exit code, nothing written).
#include "support/test_support.h"

#include <meso/io/image/image_io.h>
#include <meso/io/mesh/mesh_io.h>
#include <meso/maps/encoding.h>
#include <meso/maps/space_conversion.h>
#include <meso/tangent/tangent_space.h>

#include <gtest/gtest.h>

#include <cmath>

namespace meso {
namespace {

using test::runMeso;
using test::ScratchDir;

// A function, not a global: the test environment (MESO_SOURCE_DIR) is set by a static
// initializer in another file, whose order relative to this one is unspecified.
std::string bricks() { return test::sourcePath("data/sample/bricks_height.png"); }

std::string quoted(const std::string& s) { return "'" + s + "'"; }

Image readPixels(const std::string& path) {
    Result<LoadedImage> loaded = readImage(path);
    EXPECT_TRUE(loaded.ok()) << path;
    return loaded.ok() ? loaded->image : Image();
}

// Angle in degrees between two unit vectors, via atan2(|a × b|, a · b) in double (acos of a
// float dot product cannot resolve angles below ~0.03°).
double angleDegrees(const float* a, const float* b) {
    const double cx = double(a[1]) * b[2] - double(a[2]) * b[1];
    const double cy = double(a[2]) * b[0] - double(a[0]) * b[2];
    const double cz = double(a[0]) * b[1] - double(a[1]) * b[0];
    const double d = double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2];
    return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), d) * 180 / 3.14159265358979;
}

void writeTestImage(const std::string& path, const Image& image, int bits) {
    ImageWriteOptions options;
    options.bits = bits;
    ASSERT_TRUE(writeImage(path, image, options).ok());
}

TEST(MapsCli, Height2NormalWritesTangentSpaceMapWithMetadata) {
    ScratchDir dir("maps-h2n");
    const auto r = runMeso("height2normal " + quoted(bricks()) + " -o " + quoted(dir / "n.png") +
                           " --height-scale 16 --filter sobel");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    Result<LoadedImage> loaded = readImage(dir / "n.png");
    ASSERT_TRUE(loaded.ok());
    EXPECT_EQ(loaded->image.channels(), 3);
    EXPECT_EQ(loaded->info.metadata["encoding"], "rgb8");
    EXPECT_EQ(loaded->info.metadata["green"], "gl");
    const auto info = runMeso("info " + quoted(dir / "n.png"));
    EXPECT_NE(info.out.find("tangent-space normal map"), std::string::npos) << info.out;
    EXPECT_NE(info.out.find("green gl"), std::string::npos) << info.out;
}

TEST(MapsCli, InfoGuessesDirectXGreenOfUnlabelledMap) {
    ScratchDir dir("maps-dx");
    ASSERT_EQ(runMeso("height2normal " + quoted(bricks()) + " -o " + quoted(dir / "n.png") +
                      " --height-scale 16 --y dx")
                  .exitCode,
              0);
    // Strip the metadata: the guess must come from the pixels.
    writeTestImage(dir / "plain.png", readPixels(dir / "n.png"), 8);
    const auto info = runMeso("info " + quoted(dir / "plain.png"));
    EXPECT_NE(info.out.find("green dx"), std::string::npos) << info.out;
}

TEST(MapsCli, ColourHeightMapWarnsAndStrictRefuses) {
    ScratchDir dir("maps-colour");
    Image colour(8, 8, 3);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) colour.at(x, y, 0) = float(x) / 8, colour.at(x, y, 2) = 0.5f;
    writeTestImage(dir / "c.png", colour, 8);
    const auto warned =
        runMeso("height2normal " + quoted(dir / "c.png") + " -o " + quoted(dir / "n.png"));
    EXPECT_EQ(warned.exitCode, 0);
    EXPECT_NE(warned.err.find("warning: "), std::string::npos);
    EXPECT_NE(warned.err.find("luminance"), std::string::npos);
    const auto strict =
        runMeso("height2normal --strict " + quoted(dir / "c.png") + " -o " + quoted(dir / "s.png"));
    EXPECT_EQ(strict.exitCode, 3);
    EXPECT_EQ(strict.err.rfind("error: ", 0), 0u) << strict.err;
    EXPECT_NE(strict.err.find("colour image"), std::string::npos);
    EXPECT_EQ(test::listFiles(dir.path()), "c.png n.png");
}

TEST(MapsCli, SixteenBitEncodingRefusesHalfFloatFile) {
    ScratchDir dir("maps-lossy");
    const auto r = runMeso("height2normal " + quoted(bricks()) + " --encoding rgb16 -o " +
                           quoted(dir / "n.exr"));
    EXPECT_EQ(r.exitCode, 4);
    EXPECT_NE(r.err.find("half floats"), std::string::npos) << r.err;
    EXPECT_EQ(test::listFiles(dir.path()), "");
}

TEST(MapsCli, OutputNamingTheInputIsRefused) {
    ScratchDir dir("maps-self");
    writeTestImage(dir / "h.png", readPixels(bricks()), 16);
    const auto r =
        runMeso("height2normal " + quoted(dir / "h.png") + " -o " + quoted(dir / "h.png"));
    EXPECT_EQ(r.exitCode, 4);
}

TEST(MapsCli, MissingInputIsInputError) {
    ScratchDir dir("maps-missing");
    const auto r =
        runMeso("normal2height " + quoted(dir / "none.png") + " -o " + quoted(dir / "h.png"));
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("file not found"), std::string::npos);
    EXPECT_EQ(test::listFiles(dir.path()), "");
}

TEST(MapsCli, TypoInFilterSuggestsNearestChoice) {
    const auto r = runMeso("height2normal a.png -o b.png --filter sobell");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("did you mean 'sobel'"), std::string::npos) << r.err;
}

// convert --y twice restores the codes exactly (the flip works on codes).
TEST(MapsCli, ConvertGreenFlipIsAnInvolution) {
    ScratchDir dir("maps-flip");
    ASSERT_EQ(runMeso("height2normal " + quoted(bricks()) + " -o " + quoted(dir / "gl.png") +
                      " --height-scale 8")
                  .exitCode,
              0);
    ASSERT_EQ(runMeso("convert " + quoted(dir / "gl.png") + " --y dx -o " + quoted(dir / "dx.png"))
                  .exitCode,
              0);
    ASSERT_EQ(
        runMeso("convert " + quoted(dir / "dx.png") + " --y gl -o " + quoted(dir / "back.png"))
            .exitCode,
        0);
    const Image gl = readPixels(dir / "gl.png"), dx = readPixels(dir / "dx.png");
    EXPECT_EQ(readPixels(dir / "back.png"), gl);
    EXPECT_NE(dx, gl);
    EXPECT_FLOAT_EQ(dx.at(10, 10, 1), 1.0f - gl.at(10, 10, 1));
    EXPECT_EQ(readImage(dir / "dx.png")->info.metadata["green"], "dx");
}

// rgb8 → oct32 → rgb8 within the rgb8 quantization bound (oct32 adds ~0.002°).
TEST(MapsCli, ConvertEncodingsRoundTrip) {
    ScratchDir dir("maps-enc");
    ASSERT_EQ(runMeso("height2normal " + quoted(bricks()) + " --encoding rgb16 -o " +
                      quoted(dir / "n16.png") + " --height-scale 8")
                  .exitCode,
              0);
    ASSERT_EQ(runMeso("convert " + quoted(dir / "n16.png") + " --encoding oct32 -o " +
                      quoted(dir / "o.png"))
                  .exitCode,
              0);
    ASSERT_EQ(runMeso("convert " + quoted(dir / "o.png") + " --encoding rgb16 -o " +
                      quoted(dir / "back.png"))
                  .exitCode,
              0);
    EXPECT_EQ(readImage(dir / "o.png")->info.metadata["encoding"], "oct32");
    const Image a = *decodeNormalMap(readPixels(dir / "n16.png"), Encoding::kRgb16);
    const Image b = *decodeNormalMap(readPixels(dir / "back.png"), Encoding::kRgb16);
    double worst = 0;
    for (size_t i = 0; i < a.pixelCount(); ++i) {
        const float* p = a.data() + 3 * i;
        const float* q = b.data() + 3 * i;
        worst = std::max(worst, angleDegrees(p, q));
    }
    EXPECT_LT(worst, 0.02);
}

TEST(MapsCli, ValuesOutsideEncodingRangeAreRefused) {
    ScratchDir dir("maps-range");
    Image bad(4, 4, 3);
    for (float& v : bad.values()) v = 0.5f;
    bad.at(2, 1, 0) = 2.0f;
    writeTestImage(dir / "bad.exr", bad, 32);
    const auto r = runMeso("convert " + quoted(dir / "bad.exr") + " --input-encoding rgb8 -o " +
                           quoted(dir / "out.png"));
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("outside"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("texel (2, 1)"), std::string::npos) << r.err;
    EXPECT_EQ(test::listFiles(dir.path()), "bad.exr");
}

TEST(MapsCli, Normal2HeightRefusesObjectSpaceMap) {
    ScratchDir dir("maps-object");
    Image codes(32, 16, 3);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 32; ++x) {
            const double theta = 3.14159265 * (y + 0.5) / 16, phi = 6.2831853 * (x + 0.5) / 32;
            codes.at(x, y, 0) = float(0.5 + 0.5 * std::sin(theta) * std::cos(phi));
            codes.at(x, y, 1) = float(0.5 + 0.5 * std::sin(theta) * std::sin(phi));
            codes.at(x, y, 2) = float(0.5 + 0.5 * std::cos(theta));
        }
    writeTestImage(dir / "os.png", codes, 16);
    const auto r =
        runMeso("normal2height " + quoted(dir / "os.png") + " -o " + quoted(dir / "h.png"));
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("object-space"), std::string::npos) << r.err;
    EXPECT_EQ(test::listFiles(dir.path()), "os.png");
}

// height → normal → height on the tileable bricks through files (16-bit normals): within 5%
// RMSE of the unit height range. The error is the Fourier solve's cos²(ω/2) low-pass on the
// mortar's one-texel-sharp edges (smooth fields come back within 0.5%, see the unit tests).
TEST(MapsCli, HeightNormalHeightRoundTripThroughFiles) {
    ScratchDir dir("maps-rt");
    ASSERT_EQ(runMeso("height2normal " + quoted(bricks()) + " --encoding rgb16 -o " +
                      quoted(dir / "n.png") + " --height-scale 8")
                  .exitCode,
              0);
    const auto r = runMeso("normal2height " + quoted(dir / "n.png") + " --height-scale 8 -o " +
                           quoted(dir / "h.exr"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("integrability residual"), std::string::npos);
    const Image original = readPixels(bricks()), back = readPixels(dir / "h.exr");
    ASSERT_EQ(back.width(), original.width());
    double ma = 0, mb = 0;
    const size_t n = back.pixelCount();
    for (size_t i = 0; i < n; ++i) ma += original.data()[i], mb += back.data()[i];
    ma /= double(n), mb /= double(n);
    double se = 0;
    for (size_t i = 0; i < n; ++i) {
        const double d = (original.data()[i] - ma) - (back.data()[i] - mb);
        se += d * d;
    }
    EXPECT_LT(std::sqrt(se / double(n)), 0.05);
}

TEST(MapsCli, Normal2HeightHandlesOddNonSquareMap) {
    ScratchDir dir("maps-odd");
    Image h(45, 31, 1);
    for (int y = 0; y < 31; ++y)
        for (int x = 0; x < 45; ++x)
            h.at(x, y, 0) =
                float(0.5 + 0.4 * std::sin(6.2831853 * x / 45) * std::cos(6.2831853 * y / 31));
    writeTestImage(dir / "h.png", h, 16);
    ASSERT_EQ(
        runMeso("height2normal " + quoted(dir / "h.png") + " -o " + quoted(dir / "n.png")).exitCode,
        0);
    const auto r = runMeso("normal2height --y gl " + quoted(dir / "n.png") + " -o " +
                           quoted(dir / "back.png"));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readPixels(dir / "back.png").width(), 45);
}

// tangent → object → tangent on the sample sphere with 16-bit files: every texel the UVs cover
// comes back within 0.05° (two 16-bit requantizations: ~0.003° each, plus frame conditioning).
TEST(MapsCli, ConvertSpaceRoundTripOnSphere) {
    ScratchDir dir("maps-space");
    const std::string sphere = quoted(test::sourcePath("data/sample/sphere.obj"));
    ASSERT_EQ(runMeso("height2normal " + quoted(bricks()) + " --encoding rgb16 -o " +
                      quoted(dir / "t.png") + " --height-scale 4")
                  .exitCode,
              0);
    const auto toObject = runMeso("convert " + quoted(dir / "t.png") + " --space object --mesh " +
                                  sphere + " -o " + quoted(dir / "o.png"));
    ASSERT_EQ(toObject.exitCode, 0) << toObject.err;
    EXPECT_NE(runMeso("info " + quoted(dir / "o.png")).out.find("object-space"), std::string::npos);
    ASSERT_EQ(runMeso("convert " + quoted(dir / "o.png") + " --space tangent --mesh " + sphere +
                      " -o " + quoted(dir / "back.png"))
                  .exitCode,
              0);
    const Image a = *decodeNormalMap(readPixels(dir / "t.png"), Encoding::kRgb16);
    const Image b = *decodeNormalMap(readPixels(dir / "back.png"), Encoding::kRgb16);
    const Mesh mesh = *withTangents(*readMesh(test::sourcePath("data/sample/sphere.obj")),
                                    TangentMethod::kMikkTSpace);
    const TexelCoverage coverage = rasterizeUvTexels(mesh, 0, a.width(), a.height());
    double worst = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            if (coverage.triangle[size_t(y * a.width() + x)] < 0) continue;
            const float* p = a.pixel(x, y);
            const float* q = b.pixel(x, y);
            worst = std::max(worst, angleDegrees(p, q));
        }
    EXPECT_LT(worst, 0.05);
}

TEST(MapsCli, ConvertSpaceRefusesTangentMapAsObjectInput) {
    ScratchDir dir("maps-space-bad");
    ASSERT_EQ(
        runMeso("height2normal " + quoted(bricks()) + " -o " + quoted(dir / "t.png")).exitCode, 0);
    const auto r = runMeso("convert " + quoted(dir / "t.png") + " --space tangent --mesh " +
                           quoted(test::sourcePath("data/sample/sphere.obj")) + " -o " +
                           quoted(dir / "x.png"));
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("looks like tangent-space"), std::string::npos) << r.err;
    EXPECT_EQ(test::listFiles(dir.path()), "t.png");
}

TEST(MapsCli, DerivativeMapIsFloat) {
    ScratchDir dir("maps-deriv");
    const auto r =
        runMeso("height2normal --derivative " + quoted(bricks()) + " -o " + quoted(dir / "d.exr"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(readImage(dir / "d.exr")->info.isFloat);
}

} // namespace
} // namespace meso
