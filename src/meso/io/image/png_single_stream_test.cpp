#include <meso/io/image/png_single_stream.h>

#include <meso/io/image/png_file.h>
#include <meso/io/image/png_strips.h>

#include "support/png_bytes.h"
#include "support/test_support.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <fstream>

namespace meso {

namespace {

using test::appendPngChunk;
using test::bigEndian32;
using test::bytesOf;
using test::ScratchDir;

// The file as another tool would write it: meso's strip chunk dropped, every IDAT's data joined
// into one stream and cut into chunks of `idatBytes`, a pHYs chunk added (skipped by readers).
std::string asForeign(const std::string& png, size_t idatBytes) {
    std::string out = png.substr(0, 8), stream;
    size_t at = 8;
    for (; at + 12 <= png.size();) {
        const uint32_t size = bigEndian32(png, at);
        const std::string type = png.substr(at + 4, 4);
        if (type == "IDAT") {
            stream += png.substr(at + 8, size);
        } else if (type == "IEND") {
            appendPngChunk(out, "pHYs", std::string("\0\0\x0b\x13\0\0\x0b\x13\x01", 9));
            for (size_t s = 0; s < stream.size(); s += idatBytes)
                appendPngChunk(out, "IDAT", stream.substr(s, idatBytes));
            out += png.substr(at, 12 + size);
        } else if (type != kPngStripChunk) {
            out += png.substr(at, 12 + size);
        }
        at += 12 + size;
    }
    return out;
}

std::string written(const ScratchDir& dir, const Image& image, int bits) {
    const std::string path = dir / "source.png";
    PngWriteOptions options;
    options.bits = bits;
    options.srgbTagged = true;
    options.metadata = {{"map", "normal"}};
    MESO_CHECK(writePngFile(path, path, image, options).ok(), "test png");
    return test::readBytes(path);
}

} // namespace

// Every channel count at both depths, in IDATs of odd sizes (a row's bytes straddle chunks):
// the exact samples, and what the file states.
TEST(PngSingleStream, DecodesEveryChannelCountAtBothDepthsExactly) {
    ScratchDir dir("png-single-stream");
    for (int bits : {8, 16})
        for (int channels : {1, 2, 3, 4}) {
            const Image image = test::pngPattern(301, 203, channels);
            const std::string file = asForeign(written(dir, image, bits), 4093);
            const std::optional<LoadedImage> back = decodePngSingleStream(bytesOf(file));
            ASSERT_TRUE(back.has_value()) << bits << " bits, " << channels << " channels";
            for (size_t i = 0; i < image.values().size(); ++i) {
                const float v = image.values()[i];
                ASSERT_EQ(back->image.values()[i], bits == 8
                                                       ? dequantizeUnorm8(quantizeUnorm8(v))
                                                       : dequantizeUnorm16(quantizeUnorm16(v)))
                    << i;
            }
            EXPECT_EQ(back->info.colorSpaceTag, "sRGB");
            EXPECT_EQ(back->info.bitsPerChannel, bits);
            EXPECT_EQ(back->info.metadata.at("map"), "normal");
            if (bits == 8) {
                const std::optional<LoadedImage> codes = decodePngSingleStream(bytesOf(file), true);
                ASSERT_TRUE(codes.has_value() && codes->image.empty());
                EXPECT_EQ(codes->codes8.toImage(), back->image);
            }
        }
}

// Damage of every kind is declined, and readPngFile (libpng) still says what is wrong.
TEST(PngSingleStream, DamagedFilesAreDeclined) {
    ScratchDir dir("png-single-stream-bad");
    const std::string good = asForeign(written(dir, test::pngPattern(64, 64, 3), 8), 1000);
    ASSERT_TRUE(decodePngSingleStream(bytesOf(good)).has_value());
    const size_t firstIdat = good.find("IDAT");
    // A flipped byte in the stream (CRC no longer matches).
    std::string bad = good;
    bad[firstIdat + 40] ^= 0x5A;
    EXPECT_EQ(decodePngSingleStream(bytesOf(bad)), std::nullopt);
    // The same with the CRC fixed: zlib finds the damage, or the Adler-32 does.
    std::string recrc = bad;
    const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(recrc.data() + firstIdat), 4 + 1000);
    for (int s = 0; s < 4; ++s) recrc[firstIdat + 4 + 1000 + size_t(s)] = char(crc >> (24 - 8 * s));
    EXPECT_EQ(decodePngSingleStream(bytesOf(recrc)), std::nullopt);
    // Cut before the end: no IEND.
    EXPECT_EQ(decodePngSingleStream(bytesOf(good.substr(0, good.size() - 300))), std::nullopt);
    // Interlaced (Adam7) is libpng's.
    std::string interlaced = good;
    interlaced[8 + 8 + 12] = 1;
    EXPECT_EQ(decodePngSingleStream(bytesOf(interlaced)), std::nullopt);

    const std::string path = dir / "bad.png";
    std::ofstream(path, std::ios::binary) << recrc;
    const Result<LoadedImage> back = readPngFile(path);
    ASSERT_FALSE(back.ok());
    EXPECT_EQ(back.error().file, path);
}

// readPngFile takes this path for a file without meso's strip chunk.
TEST(PngSingleStream, ReadPngFileGivesTheSameImage) {
    ScratchDir dir("png-single-stream-read");
    const std::string path = dir / "foreign.png";
    std::ofstream(path, std::ios::binary)
        << asForeign(written(dir, test::pngPattern(90, 70, 4), 16), 777);
    const Result<LoadedImage> back = readPngFile(path);
    ASSERT_TRUE(back.ok()) << back.error().message();
    EXPECT_EQ(back->image, decodePngSingleStream(bytesOf(test::readBytes(path)))->image);
}

} // namespace meso
