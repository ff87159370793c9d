#include <meso/io/image/image_io.h>

#include "support/test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <span>

namespace meso {

namespace fs = std::filesystem;

namespace {

// One scratch folder for the whole suite, removed when the test binary exits.
fs::path scratch() {
    static const test::ScratchDir dir("image-io");
    return dir.path();
}

Image gradient(int w, int h, int channels) {
    Image image(w, h, channels);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < channels; ++c)
                image.at(x, y, c) = float((x * 7 + y * 13 + c * 29) % 97) / 96.0f;
    return image;
}

float maxDifference(const Image& a, const Image& b) {
    float worst = 0;
    for (size_t i = 0; i < a.values().size(); ++i)
        worst = std::max(worst, std::abs(a.values()[i] - b.values()[i]));
    return worst;
}

struct FormatCase {
    const char* extension;
    int bits;
    int channels;
    float tolerance;
};

} // namespace

TEST(ImageIo, RoundTripsEveryWritableFormat) {
    const FormatCase cases[] = {
        {".png", 8, 3, 0.5001f / 255},    {".png", 16, 4, 0.5001f / 65535},
        {".tga", 8, 4, 0.5001f / 255},    {".tif", 8, 1, 0.5001f / 255},
        {".tif", 16, 3, 0.5001f / 65535}, {".tif", 32, 3, 0.0f},
        {".exr", 16, 3, 1e-3f},           {".exr", 32, 4, 0.0f},
        {".hdr", 32, 3, 0.01f},
    };
    for (const FormatCase& c : cases) {
        SCOPED_TRACE(std::string(c.extension) + " " + std::to_string(c.bits));
        const Image image = gradient(37, 23, c.channels);
        const std::string path =
            (scratch() / ("rt" + std::to_string(c.bits) + c.extension)).string();
        ImageWriteOptions options;
        options.bits = c.bits;
        ASSERT_TRUE(writeImage(path, image, options).ok());
        Result<LoadedImage> back = readImage(path);
        ASSERT_TRUE(back.ok()) << back.error().message();
        ASSERT_EQ(back->image.width(), 37);
        ASSERT_EQ(back->image.height(), 23);
        ASSERT_EQ(back->image.channels(), c.channels);
        EXPECT_LE(maxDifference(image, back->image), c.tolerance);
    }
}

TEST(ImageIo, ReadsJpeg) {
    // JPEG is an input-only format: make one with OpenImageIO's writer through a PNG-free path.
    Image image(16, 16, 3); // smooth, so that JPEG's loss stays small
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            for (int c = 0; c < 3; ++c) image.at(x, y, c) = 0.2f + 0.02f * float(x + y);
    const std::string png = (scratch() / "for-jpeg.png").string();
    ASSERT_TRUE(writeImage(png, image, {}).ok());
    const std::string jpeg = (scratch() / "photo.jpg").string();
    ASSERT_EQ(std::system(("oiiotool '" + png + "' -o '" + jpeg + "' 2>/dev/null").c_str()), 0);
    Result<LoadedImage> back = readImage(jpeg);
    ASSERT_TRUE(back.ok()) << back.error().message();
    EXPECT_EQ(back->info.format, "jpeg");
    EXPECT_LE(maxDifference(image, back->image), 0.05f); // lossy
}

// Images held in memory (GLB textures) read as their files do: a PNG by meso's own reader, a
// JPEG through the image reader process (which gets the memory file's descriptor), both in
// sRGB; a damaged one is an error that names the texture, not the memory file.
TEST(ImageIo, ReadsImagesFromMemoryAsFromFiles) {
    Image image(64, 48, 3);
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 3; ++c) image.at(x, y, c) = 0.1f + 0.01f * float(x + y + 7 * c);
    const std::string png = (scratch() / "embedded.png").string();
    ASSERT_TRUE(writeImage(png, image, {}).ok());
    const std::string jpeg = (scratch() / "embedded.jpg").string();
    ASSERT_EQ(std::system(("oiiotool '" + png + "' -o '" + jpeg + "' 2>/dev/null").c_str()), 0);
    for (const std::string& path : {png, jpeg}) {
        const std::string text = test::readBytes(path);
        const std::span<const unsigned char> bytes(
            reinterpret_cast<const unsigned char*>(text.data()), text.size());
        Result<LoadedImage> fromFile = readImage(path, ColorSpace::kSrgb);
        Result<LoadedImage> fromMemory =
            readImageBytes(bytes, "scene.glb#image0", ColorSpace::kSrgb);
        ASSERT_TRUE(fromFile.ok() && fromMemory.ok()) << path;
        EXPECT_EQ(fromMemory->info.format, fromFile->info.format) << path;
        EXPECT_EQ(fromMemory->image, fromFile->image) << path;
    }
    const std::string text = test::readBytes(png);
    const std::span<const unsigned char> cut(reinterpret_cast<const unsigned char*>(text.data()),
                                             text.size() / 2);
    Result<LoadedImage> damaged = readImageBytes(cut, "scene.glb#image1");
    ASSERT_FALSE(damaged.ok());
    EXPECT_EQ(damaged.error().file, "scene.glb#image1");
    EXPECT_EQ(damaged.error().message().find("/proc/self/fd"), std::string::npos)
        << damaged.error().message();
    const std::string jpegText = test::readBytes(jpeg);
    const std::span<const unsigned char> cutJpeg(
        reinterpret_cast<const unsigned char*>(jpegText.data()), 40);
    Result<LoadedImage> damagedJpeg = readImageBytes(cutJpeg, "scene.glb#image2");
    ASSERT_FALSE(damagedJpeg.ok());
    EXPECT_EQ(damagedJpeg.error().file, "scene.glb#image2") << damagedJpeg.error().message();
    EXPECT_EQ(damagedJpeg.error().message().find("/proc/self/fd"), std::string::npos)
        << damagedJpeg.error().message();
}

TEST(ImageIo, SrgbColourRoundTripsAndIsStoredEncoded) {
    Image albedo(4, 1, 3);
    for (int x = 0; x < 4; ++x)
        for (int c = 0; c < 3; ++c) albedo.at(x, 0, c) = 0.2f * float(x + 1);
    const std::string path = (scratch() / "albedo.png").string();
    ImageWriteOptions options;
    options.space = ColorSpace::kSrgb;
    ASSERT_TRUE(writeImage(path, albedo, options).ok());
    Result<LoadedImage> raw = readImage(path, ColorSpace::kLinear);
    ASSERT_TRUE(raw.ok());
    // The file holds sRGB codes: linear 0.2 is stored as about 0.4845.
    EXPECT_NEAR(raw->image.at(0, 0, 0), linearToSrgb(0.2f), 0.5f / 255);
    Result<LoadedImage> decoded = readImage(path, ColorSpace::kSrgb);
    ASSERT_TRUE(decoded.ok());
    EXPECT_NEAR(decoded->image.at(0, 0, 0), 0.2f, 2e-3f);
}

TEST(ImageIo, MetadataRoundTripsWhereTheFormatAllows) {
    for (const char* ext : {".png", ".exr", ".tif"}) {
        SCOPED_TRACE(ext);
        const std::string path = (scratch() / (std::string("meta") + ext)).string();
        ImageWriteOptions options;
        options.bits = 16;
        options.metadata["displacement_min"] = "-0.125";
        options.metadata["displacement_max"] = "0.5";
        ASSERT_TRUE(writeImage(path, gradient(8, 8, 1), options).ok());
        Result<LoadedImage> back = readImage(path);
        ASSERT_TRUE(back.ok());
        EXPECT_EQ(back->info.metadata["displacement_min"], "-0.125");
        EXPECT_EQ(back->info.metadata["displacement_max"], "0.5");
    }
}

TEST(ImageIo, MissingFileIsAnInputError) {
    Result<LoadedImage> r = readImage("/nonexistent/height.png");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind, ErrorKind::kInput);
    EXPECT_EQ(r.error().message(), "file not found '/nonexistent/height.png'");
}

TEST(ImageIo, TruncatedPngIsRefused) {
    const std::string good = (scratch() / "whole.png").string();
    ASSERT_TRUE(writeImage(good, gradient(64, 64, 3), {}).ok());
    std::ifstream in(good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    const std::string cut = (scratch() / "cut.png").string();
    std::ofstream(cut, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size() / 2));
    Result<LoadedImage> r = readImage(cut);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().file, cut);
}

TEST(ImageIo, OversizedImageIsRefusedBeforeDecoding) {
    // A TGA header claiming 40000 x 2 pixels, with no pixel data behind it.
    const unsigned char header[18] = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x40, 0x9C, 2, 0, 24, 0};
    const std::string path = (scratch() / "huge.tga").string();
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(header), 18);
    Result<LoadedImage> r = readImage(path);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().problem.find("larger than 32768"), std::string::npos)
        << r.error().message();
}

TEST(ImageIo, ImageOverFourGibDecodedIsRefused) {
    // 32000 x 32000 RGBA: within the side limit, but 16 GB as float32.
    const unsigned char header[18] = {0, 0, 2, 0,    0,    0,    0,    0,  0,
                                      0, 0, 0, 0x00, 0x7D, 0x00, 0x7D, 32, 8};
    const std::string path = (scratch() / "vast.tga").string();
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(header), 18);
    Result<LoadedImage> r = readImage(path);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().problem.find("larger than 4 GiB"), std::string::npos)
        << r.error().message();
}

// An 18-byte TGA header claiming `side` x `side` RGB pixels, with no pixel data behind it.
std::string tgaHeaderOnly(const std::string& name, int side) {
    const unsigned char header[18] = {0,
                                      0,
                                      2,
                                      0,
                                      0,
                                      0,
                                      0,
                                      0,
                                      0,
                                      0,
                                      0,
                                      0,
                                      uint8_t(side),
                                      uint8_t(side >> 8),
                                      uint8_t(side),
                                      uint8_t(side >> 8),
                                      24,
                                      0};
    const std::string path = (scratch() / name).string();
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(header), 18);
    return path;
}

TEST(ImageIo, ImageClaimingFarMoreThanItsFileHoldsIsRefused) {
    // 8000 x 8000 RGB (768 MB as float32) in 18 bytes.
    Result<LoadedImage> r = readImage(tgaHeaderOnly("claims.tga", 8000));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().problem.find("the file is damaged"), std::string::npos)
        << r.error().message();
}

TEST(ImageIo, TgaClaimingMorePixelsThanItsBytesCanHoldIsRefused) {
    // 1000 x 1000 in 18 bytes: RLE holds at most 64 pixels a byte, and OpenImageIO's TGA
    // reader would allocate the whole image first.
    Result<LoadedImage> r = readImage(tgaHeaderOnly("short.tga", 1000));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().problem.find("cannot hold"), std::string::npos) << r.error().message();
}

TEST(ImageIo, FileReadsByItsSignatureWhateverItsExtension) {
    const std::string tiff = (scratch() / "named.tif").string();
    ASSERT_TRUE(writeImage(tiff, gradient(9, 5, 3), {}).ok());
    const std::string misnamed = (scratch() / "tiff-named.tga").string();
    fs::copy_file(tiff, misnamed, fs::copy_options::overwrite_existing);
    Result<LoadedImage> r = readImage(misnamed);
    ASSERT_TRUE(r.ok()) << r.error().message();
    EXPECT_EQ(r->info.format, "tiff");
    EXPECT_EQ(maxDifference(r->image, readImage(tiff)->image), 0.0f);
}

TEST(ImageIo, DamagedExrIsRefusedBeforeOpenExrReadsIt) {
    const std::string path = (scratch() / "damaged.exr").string();
    ASSERT_TRUE(writeImage(path, gradient(16, 16, 3), {}).ok());
    std::string bytes = test::readBytes(path);
    // The channel list's size becomes a gigabyte.
    const std::string attribute("channels\0chlist\0", 16);
    const size_t at = bytes.find(attribute);
    ASSERT_NE(at, std::string::npos);
    bytes.replace(at + attribute.size(), 4, std::string("\0\0\0\x40", 4));
    std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
    Result<LoadedImage> r = readImage(path);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().problem.find("OpenEXR attribute 'channels'"), std::string::npos)
        << r.error().message();
}

TEST(ImageIo, TiffWhoseStripsCannotBeReadStopsAtTheFirstBand) {
    // 11016 x 1800 x 12 channels in 4859 bytes, just inside the size-per-byte cap; every strip's
    // byte count runs past the end. OpenImageIO decodes such strips as zeros and fails only at
    // the end (1.4 s and 317 MB); meso stops at the first band's failure, with its first line.
    const std::string bytes =
        test::readBytes(test::sourcePath("tests/fuzz/regressions/images/"
                                         "tiff_unreadable_strips_decoded_as_zeros"));
    const std::string path = (scratch() / "unreadable-strips.tif").string();
    std::ofstream(path, std::ios::binary)
        .write(bytes.data() + 1, std::streamsize(bytes.size() - 1));
    Result<LoadedImage> r = readImage(path);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message().find('\n'), std::string::npos) << r.error().message();
    EXPECT_NE(r.error().problem.find("cannot decode image: TIFFReadRawStrip failed reading line "
                                     "y=0,"),
              std::string::npos)
        << r.error().message();
}

TEST(ImageIo, UnknownOutputExtensionWritesNothing) {
    const std::string path = (scratch() / "out.xyz").string();
    const Status s = writeImage(path, gradient(2, 2, 1), {});
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::kOutput);
    EXPECT_FALSE(fs::exists(path));
}

} // namespace meso
