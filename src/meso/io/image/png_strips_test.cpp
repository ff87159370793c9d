#include <meso/io/image/png_strips.h>

#include <meso/io/image/png_file.h>

#include "support/png_bytes.h"
#include "support/test_support.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <vector>

namespace meso {

namespace {

using test::appendPngChunk;
using test::bigEndian32;
using test::bytesOf;
using test::ScratchDir;

// The file's chunks with `edit` applied to the strip chunk's data (empty result: dropped).
std::string withStripChunk(const std::string& png, std::string (*edit)(std::string)) {
    std::string out = png.substr(0, 8);
    for (size_t at = 8; at + 12 <= png.size();) {
        const uint32_t size = bigEndian32(png, at);
        const std::string type = png.substr(at + 4, 4);
        if (type != kPngStripChunk) {
            out += png.substr(at, 12 + size);
        } else if (const std::string data = edit(png.substr(at + 8, size)); !data.empty()) {
            appendPngChunk(out, type, data);
        }
        at += 12 + size;
    }
    return out;
}

} // namespace

// Every channel count at both depths, in many strips: the parallel decoder gives what libpng
// gives for the same file without the strip chunk, values and what the file states.
TEST(PngStrips, DecodeAsLibpngDoes) {
    ScratchDir dir("png-strips-decode");
    for (int bits : {8, 16})
        for (int channels : {1, 2, 3, 4}) {
            const std::string path = dir / "strips.png", plain = dir / "plain.png";
            PngWriteOptions options;
            options.bits = bits;
            options.metadata = {{"map", "normal"}, {"note", "h\xC3\xB6he"}};
            ASSERT_TRUE(
                writePngFile(path, path, test::pngPattern(300, 700, channels), options).ok());
            const std::string bytes = test::readBytes(path);
            std::ofstream(plain, std::ios::binary)
                << withStripChunk(bytes, [](std::string) { return std::string(); });
            ASSERT_EQ(decodePngStrips(bytesOf(test::readBytes(plain))), std::nullopt);
            const std::optional<LoadedImage> fast = decodePngStrips(bytesOf(bytes));
            ASSERT_TRUE(fast.has_value()) << bits << " bits, " << channels << " channels";
            const Result<LoadedImage> reference = readPngFile(plain);
            ASSERT_TRUE(reference.ok()) << reference.error().message();
            EXPECT_EQ(fast->image, reference->image) << bits << " bits, " << channels;
            EXPECT_EQ(fast->info.metadata, reference->info.metadata);
            EXPECT_EQ(fast->info.colorSpaceTag, reference->info.colorSpaceTag);
            EXPECT_EQ(fast->info.bitsPerChannel, reference->info.bitsPerChannel);
            // 8-bit codes, from either decoder, are the same samples.
            if (bits == 8)
                for (const std::string& file : {path, plain}) {
                    const Result<LoadedImage> codes = readPngFile(file, true);
                    ASSERT_TRUE(codes.ok() && codes->image.empty());
                    EXPECT_EQ(codes->codes8.toImage(), reference->image);
                }
        }
}

// A strip chunk that does not describe the pixels (here: the wrong rows per strip) is declined,
// and the file still reads, through libpng.
TEST(PngStrips, ChunkThatDoesNotFitIsIgnored) {
    ScratchDir dir("png-strips-wrong");
    const std::string path = dir / "wrong.png";
    const Image image = test::pngPattern(256, 600, 3);
    ASSERT_TRUE(writePngFile(path, path, image, {}).ok());
    const Result<LoadedImage> original = readPngFile(path);
    ASSERT_TRUE(original.ok());
    const std::string wrong = withStripChunk(test::readBytes(path), [](std::string data) {
        data[4] = char(uint8_t(data[4]) + 1);
        return data;
    });
    ASSERT_EQ(decodePngStrips(bytesOf(wrong)), std::nullopt);
    std::ofstream(path, std::ios::binary) << wrong;
    const Result<LoadedImage> back = readPngFile(path);
    ASSERT_TRUE(back.ok()) << back.error().message();
    EXPECT_EQ(back->image, original->image);
}

// Each strip but the first starts on a row filtered without the row above (None or Sub), and
// the strip chunk states the rows per strip the writer used.
TEST(PngStrips, WriterLaysOutIndependentStrips) {
    ScratchDir dir("png-strips-layout");
    const std::string path = dir / "layout.png";
    ASSERT_TRUE(writePngFile(path, path, test::pngPattern(512, 400, 3), {}).ok());
    const std::string bytes = test::readBytes(path);
    uint32_t rowsPerStrip = 0, idats = 0;
    std::string deflated;
    for (size_t at = 8; at + 12 <= bytes.size();) {
        const uint32_t size = bigEndian32(bytes, at);
        const std::string type = bytes.substr(at + 4, 4);
        if (type == kPngStripChunk) rowsPerStrip = bigEndian32(bytes, at + 9);
        if (type == "IDAT") ++idats, deflated += bytes.substr(at + 8, size);
        at += 12 + size;
    }
    ASSERT_GT(rowsPerStrip, 0u);
    EXPECT_EQ(idats, (400 + rowsPerStrip - 1) / rowsPerStrip);
    EXPECT_GT(idats, 2u);
    std::string filtered(400 * (512 * 3 + 1), '\0');
    uLongf size = uLongf(filtered.size());
    ASSERT_EQ(uncompress(reinterpret_cast<Bytef*>(filtered.data()), &size,
                         reinterpret_cast<const Bytef*>(deflated.data()), uLong(deflated.size())),
              Z_OK);
    for (uint32_t y = rowsPerStrip; y < 400; y += rowsPerStrip)
        EXPECT_LE(uint8_t(filtered[y * (512 * 3 + 1)]), 1) << "row " << y;
}

// Every filter type at every pixel size from 1 to 8 bytes, with and without a row above, against
// the PNG specification's definitions written out byte by byte: the vector paths (3 to 8 bytes
// a pixel) must give the same bytes.
TEST(PngStrips, UnfilterMatchesTheSpecificationAtEveryPixelSize) {
    const auto paethSpec = [](int a, int b, int c) {
        const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
        if (pa <= pb && pa <= pc) return a;
        return pb <= pc ? b : c;
    };
    uint32_t state = 12345;
    const auto next = [&state] { return uint8_t((state = state * 1664525u + 1013904223u) >> 24); };
    for (size_t bpp = 1; bpp <= 8; ++bpp)
        for (int filter = 0; filter <= 4; ++filter)
            for (const bool hasAbove : {false, true}) {
                const size_t rowBytes = bpp * 37;
                std::vector<unsigned char> above(rowBytes), line(rowBytes + 1);
                for (unsigned char& v : above) v = next();
                line[0] = uint8_t(filter);
                for (size_t i = 1; i <= rowBytes; ++i) line[i] = next();
                std::vector<unsigned char> expected(line.begin() + 1, line.end());
                for (size_t i = 0; i < rowBytes; ++i) {
                    const int a = i >= bpp ? expected[i - bpp] : 0;
                    const int b = hasAbove ? above[i] : 0;
                    const int c = hasAbove && i >= bpp ? above[i - bpp] : 0;
                    const int predicted = filter == 1   ? a
                                          : filter == 2 ? b
                                          : filter == 3 ? (a + b) >> 1
                                          : filter == 4 ? paethSpec(a, b, c)
                                                        : 0;
                    expected[i] = uint8_t(expected[i] + predicted);
                }
                ASSERT_TRUE(
                    unfilterPngLine(line.data(), hasAbove ? above.data() : nullptr, rowBytes, bpp));
                EXPECT_TRUE(std::equal(expected.begin(), expected.end(), line.begin() + 1))
                    << "filter " << filter << ", " << bpp << " bytes a pixel, above " << hasAbove;
            }
    unsigned char unknown[4] = {5, 1, 2, 3};
    EXPECT_FALSE(unfilterPngLine(unknown, nullptr, 3, 3));
}

} // namespace meso
