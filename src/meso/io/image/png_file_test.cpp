#include <meso/io/image/png_file.h>

#include <meso/core/parallel.h>
#include <meso/io/image/oiio_backend.h>

#include "support/png_bytes.h"
#include "support/test_support.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <fstream>
#include <iterator>

namespace meso {

namespace {

using test::appendBigEndian32;
using test::appendPngChunk;
using test::ScratchDir;

Image pattern(int w, int h, int channels) {
    Image image(w, h, channels);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < channels; ++c)
                image.at(x, y, c) = float((x * 7 + y * 13 + c * 29 + (x * y) % 11) % 251) / 250.0f;
    return image;
}

std::string fileBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// A PNG assembled by hand (unfiltered scanlines, one zlib stream), independent of meso's
// writer, for the colour types and depths meso never writes.
void writeHandmadePng(const std::string& path, int w, int h, int bitDepth, int colorType,
                      const std::string& scanlines, const std::string& extraChunks = {}) {
    std::string png = "\x89PNG\r\n\x1a\n";
    std::string ihdr;
    appendBigEndian32(ihdr, uint32_t(w));
    appendBigEndian32(ihdr, uint32_t(h));
    ihdr += {char(bitDepth), char(colorType), 0, 0, 0};
    appendPngChunk(png, "IHDR", ihdr);
    png += extraChunks;
    uLongf size = compressBound(uLong(scanlines.size()));
    std::string compressed(size, '\0');
    compress(reinterpret_cast<Bytef*>(compressed.data()), &size,
             reinterpret_cast<const Bytef*>(scanlines.data()), uLong(scanlines.size()));
    compressed.resize(size);
    appendPngChunk(png, "IDAT", compressed);
    appendPngChunk(png, "IEND", "");
    std::ofstream(path, std::ios::binary) << png;
}

} // namespace

TEST(PngFile, RoundTripsEveryChannelCountAtBothDepthsExactly) {
    ScratchDir dir("png-roundtrip");
    for (int bits : {8, 16})
        for (int channels = 1; channels <= 4; ++channels) {
            const Image image = pattern(53, 29, channels);
            const std::string path =
                dir / ("p" + std::to_string(bits) + std::to_string(channels) + ".png");
            PngWriteOptions options;
            options.bits = bits;
            ASSERT_TRUE(writePngFile(path, path, image, options).ok());
            const Result<LoadedImage> back = readPngFile(path);
            ASSERT_TRUE(back.ok()) << back.error().message();
            ASSERT_EQ(back->image.channels(), channels);
            EXPECT_EQ(back->info.bitsPerChannel, bits);
            for (size_t i = 0; i < image.values().size(); ++i) {
                const float v = image.values()[i];
                const float expected = bits == 8 ? dequantizeUnorm8(quantizeUnorm8(v))
                                                 : dequantizeUnorm16(quantizeUnorm16(v));
                ASSERT_EQ(back->image.values()[i], expected) << "bits " << bits << " value " << i;
            }
        }
}

// OpenImageIO's PNG reader checks meso's strip-wise deflate stream (dictionaries, sync
// flushes, the combined Adler-32) independently of meso's reader.
TEST(PngFile, ManyStripImageDecodesInOpenImageIo) {
    ScratchDir dir("png-strips");
    const Image image = pattern(640, 480, 3); // 1.8 MB of 16-bit rows: eight strips of 68 rows
    const std::string path = dir / "strips.png";
    PngWriteOptions options;
    options.bits = 16;
    ASSERT_TRUE(writePngFile(path, path, image, options).ok());
    const Result<const OiioBackend*> oiio = oiioBackend(path);
    ASSERT_TRUE(oiio.ok()) << oiio.error().message();
    const Result<LoadedImage> back = (*oiio)->readImage(path);
    ASSERT_TRUE(back.ok()) << back.error().message();
    ASSERT_EQ(back->image.width(), 640);
    for (size_t i = 0; i < image.values().size(); i += 97)
        ASSERT_EQ(back->image.values()[i], dequantizeUnorm16(quantizeUnorm16(image.values()[i])));
}

TEST(PngFile, SameBytesAtAnyThreadCount) {
    ScratchDir dir("png-threads");
    const Image image = pattern(700, 300, 3);
    std::string bytes[2];
    for (int threads : {1, 2}) {
        ThreadLimit limit(threads);
        const std::string path = dir / ("t" + std::to_string(threads) + ".png");
        ASSERT_TRUE(writePngFile(path, path, image, {}).ok());
        bytes[threads - 1] = fileBytes(path);
    }
    EXPECT_GT(bytes[0].size(), 1000u);
    EXPECT_EQ(bytes[0], bytes[1]);
}

TEST(PngFile, StatesItsColourSpaceAndMetadata) {
    ScratchDir dir("png-tags");
    PngWriteOptions options;
    options.metadata = {{"height_min", "-0.25"}, {"note", "h\xC3\xB6he"}}; // non-ASCII: iTXt
    ASSERT_TRUE(writePngFile(dir / "lin.png", "lin.png", pattern(8, 8, 3), options).ok());
    options.srgbTagged = true;
    ASSERT_TRUE(writePngFile(dir / "srgb.png", "srgb.png", pattern(8, 8, 3), options).ok());
    const Result<LoadedImage> linear = readPngFile(dir / "lin.png");
    const Result<LoadedImage> srgb = readPngFile(dir / "srgb.png");
    ASSERT_TRUE(linear.ok() && srgb.ok());
    EXPECT_EQ(linear->info.colorSpaceTag, "Linear");
    EXPECT_EQ(srgb->info.colorSpaceTag, "sRGB");
    EXPECT_EQ(linear->info.metadata.at("height_min"), "-0.25");
    EXPECT_EQ(linear->info.metadata.at("note"), "h\xC3\xB6he");
}

TEST(PngFile, ReadsPaletteWithTransparencyAsRgba) {
    ScratchDir dir("png-palette");
    std::string plte = std::string("\xFF\x00\x00", 3) + std::string("\x00\x80\xFF", 3);
    std::string chunks;
    appendPngChunk(chunks, "PLTE", plte);
    appendPngChunk(chunks, "tRNS", std::string("\x40", 1)); // entry 0 at alpha 64, entry 1 opaque
    const std::string rows = std::string("\x00\x00\x01", 3) + std::string("\x00\x01\x00", 3);
    writeHandmadePng(dir / "palette.png", 2, 2, 8, 3, rows, chunks);
    const Result<LoadedImage> back = readPngFile(dir / "palette.png");
    ASSERT_TRUE(back.ok()) << back.error().message();
    ASSERT_EQ(back->image.channels(), 4);
    EXPECT_EQ(back->image.at(0, 0, 0), 1.0f);
    EXPECT_EQ(back->image.at(0, 0, 3), 64.0f / 255.0f);
    EXPECT_EQ(back->image.at(1, 0, 1), 128.0f / 255.0f);
    EXPECT_EQ(back->image.at(1, 0, 3), 1.0f);
    EXPECT_EQ(back->image.at(0, 1, 2), 1.0f);
}

TEST(PngFile, ExpandsTwoBitGreyToFullRange) {
    ScratchDir dir("png-grey2");
    // One row of four 2-bit samples 0, 1, 2, 3: 0b00011011.
    writeHandmadePng(dir / "grey2.png", 4, 1, 2, 0, std::string("\x00\x1B", 2));
    const Result<LoadedImage> back = readPngFile(dir / "grey2.png");
    ASSERT_TRUE(back.ok()) << back.error().message();
    ASSERT_EQ(back->image.channels(), 1);
    EXPECT_EQ(back->info.bitsPerChannel, 2);
    for (int x = 0; x < 4; ++x) EXPECT_FLOAT_EQ(back->image.at(x, 0, 0), float(x) / 3.0f);
}

TEST(PngFile, OversizedImageIsRefusedBeforeDecoding) {
    ScratchDir dir("png-huge");
    // The header claims 40000 x 2 pixels; the data is never reached.
    writeHandmadePng(dir / "wide.png", 40000, 2, 8, 0, std::string(2 * 40001, '\0'));
    const Result<LoadedImage> back = readPngFile(dir / "wide.png");
    ASSERT_FALSE(back.ok());
    EXPECT_EQ(back.error().problem, "image is 40000x2, larger than 32768 on a side");
}

TEST(PngFile, CorruptDataIsOneInputError) {
    ScratchDir dir("png-corrupt");
    const std::string path = dir / "bad.png";
    ASSERT_TRUE(writePngFile(path, path, pattern(64, 64, 3), {}).ok());
    std::string bytes = fileBytes(path);
    bytes[bytes.size() / 2] ^= 0x5A; // inside IDAT: its CRC no longer matches
    std::ofstream(path, std::ios::binary) << bytes;
    const Result<LoadedImage> back = readPngFile(path);
    ASSERT_FALSE(back.ok());
    EXPECT_EQ(back.error().kind, ErrorKind::kInput);
    EXPECT_EQ(back.error().file, path);
    EXPECT_EQ(back.error().message().find('\n'), std::string::npos);
}

} // namespace meso
