#include <meso/io/image/exr_header.h>

#include <meso/io/image/image_io.h>
#include <meso/io/little_endian.h>
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace meso {

namespace {

// An OpenEXR header assembled attribute by attribute, as OpenEXR lays it out.
class ExrBytes {
public:
    ExrBytes() {
        putU32(mBytes, 20000630);
        putU32(mBytes, 2);
    }
    ExrBytes& attribute(const std::string& name, const std::string& type,
                        const std::vector<uint8_t>& value, int32_t statedSize = -1) {
        text(name);
        text(type);
        putU32(mBytes, uint32_t(statedSize >= 0 ? statedSize : int32_t(value.size())));
        mBytes.insert(mBytes.end(), value.begin(), value.end());
        return *this;
    }
    // One half channel "Y", an uncompressed W x H data window, the header's end and room for
    // `offsets` chunk offsets.
    ExrBytes& image(int32_t width, int32_t height, size_t offsets) {
        std::vector<uint8_t> channels = {'Y', 0};
        for (uint32_t v : {1u, 0u, 1u, 1u}) putU32(channels, v); // half, linear, x/y sampling
        channels.push_back(0);
        attribute("channels", "chlist", channels);
        attribute("compression", "compression", {0});
        std::vector<uint8_t> window;
        for (int32_t v : {0, 0, width - 1, height - 1}) putU32(window, uint32_t(v));
        attribute("dataWindow", "box2i", window);
        mBytes.push_back(0);
        mBytes.resize(mBytes.size() + 8 * offsets);
        return *this;
    }
    Status check() const { return checkExrHeader(mBytes, "test.exr"); }

private:
    void text(const std::string& s) {
        mBytes.insert(mBytes.end(), s.begin(), s.end());
        mBytes.push_back(0);
    }
    std::vector<uint8_t> mBytes;
};

void expectRefused(const Status& status, const std::string& why) {
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().kind, ErrorKind::kInput);
    EXPECT_NE(status.error().problem.find(why), std::string::npos) << status.error().message();
}

} // namespace

TEST(ExrHeader, AcceptsAWellFormedHeader) { EXPECT_TRUE(ExrBytes().image(8, 8, 8).check().ok()); }

TEST(ExrHeader, AcceptsWhatOpenExrWrites) {
    const test::ScratchDir dir("exr-header");
    const std::string path = dir / "written.exr";
    ASSERT_TRUE(writeImage(path, Image(33, 17, 3), {}).ok());
    EXPECT_TRUE(checkExrHeaderFile(path).ok());
}

TEST(ExrHeader, OtherBytesPass) {
    const std::vector<uint8_t> tiff = {'I', 'I', 42, 0, 8, 0, 0, 0};
    EXPECT_TRUE(checkExrHeader(tiff, "x.tif").ok());
}

TEST(ExrHeader, AttributeRunningPastTheEndIsRefused) {
    // A comment that claims a gigabyte: OpenEXR would allocate and zero it before reading.
    expectRefused(ExrBytes().attribute("comments", "string", {'h', 'i'}, 1 << 30).check(),
                  "runs past the end");
}

TEST(ExrHeader, ChannelListShorterThanItsSizeIsRefused) {
    // OpenEXR reads a chlist up to its zero byte, whatever size the header states; the bytes
    // left over would be read as the next attribute's name, type and size.
    std::vector<uint8_t> channels = {'Y', 0};
    for (uint32_t v : {1u, 0u, 1u, 1u}) putU32(channels, v);
    channels.push_back(0);
    channels.resize(channels.size() + 12, 0xff);
    expectRefused(ExrBytes().attribute("channels", "chlist", channels).check(), "does not fill");
}

TEST(ExrHeader, FixedSizeAttributeOfAnotherSizeIsRefused) {
    expectRefused(ExrBytes().attribute("compression", "compression", {0, 0, 0, 0}).check(),
                  "does not fill");
}

TEST(ExrHeader, DataWindowOverTheSideLimitIsRefused) {
    expectRefused(ExrBytes().image(kMaxImageSide + 1, 1, 1).check(), "larger than 32768");
}

TEST(ExrHeader, EmptyDataWindowIsRefused) {
    expectRefused(ExrBytes().image(0, 4, 4).check(), "empty");
}

TEST(ExrHeader, MoreChunksThanTheFileHoldsOffsetsForIsRefused) {
    // 30000 uncompressed scan lines are 30000 chunks: 240000 bytes of offsets, in a tiny file.
    expectRefused(ExrBytes().image(4, 30000, 10).check(), "room for the offsets");
}

TEST(ExrHeader, HeaderCutShortIsRefused) {
    expectRefused(ExrBytes().attribute("comments", "string", {'a'}).check(), "cut short");
}

} // namespace meso
