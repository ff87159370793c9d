// 8-bit codes as an 8-bit file stores them (value = code / 255, dequantizeUnorm8), row-major,
// channels interleaved: the form a path that never needs floats keeps. Block compression of an
// 8-bit map reads it directly, touching a quarter of the memory a float Image would (on virtual
// machines a fresh page costs more than the arithmetic done on it; see huge_pages.h).
//
// It has the accessors of Image, so code templated on the image reads either; sampleValue()
// turns a sample into the float the Image of the same file would hold, bit for bit.
#pragma once

#include <meso/core/check.h>
#include <meso/core/huge_pages.h>
#include <meso/core/image.h>

#include <cstdint>
#include <vector>

namespace meso {

class CodeImage8 {
public:
    CodeImage8() = default;
    // Zero codes. Width, height and channels as Image's.
    CodeImage8(int width, int height, int channels)
        : mWidth(width), mHeight(height), mChannels(channels) {
        MESO_CHECK(width > 0 && height > 0, "image size must be positive");
        MESO_CHECK(channels >= 1 && channels <= 4, "image channel count must be 1 to 4");
        mCodes.resize(size_t(width) * size_t(height) * size_t(channels));
    }

    int width() const { return mWidth; }
    int height() const { return mHeight; }
    int channels() const { return mChannels; }
    bool empty() const { return mCodes.empty(); }
    size_t pixelCount() const { return size_t(mWidth) * size_t(mHeight); }
    uint8_t* data() { return mCodes.data(); }
    const uint8_t* data() const { return mCodes.data(); }
    uint8_t* pixel(int x, int y) { return mCodes.data() + index(x, y); }
    const uint8_t* pixel(int x, int y) const { return mCodes.data() + index(x, y); }
    uint8_t* row(int y) { return pixel(0, y); }

    // The float Image of the same codes.
    Image toImage() const {
        Image image(mWidth, mHeight, mChannels);
        for (size_t i = 0; i < mCodes.size(); ++i) image.data()[i] = dequantizeUnorm8(mCodes[i]);
        return image;
    }

private:
    size_t index(int x, int y) const {
        return (size_t(y) * size_t(mWidth) + size_t(x)) * size_t(mChannels);
    }

    int mWidth = 0, mHeight = 0, mChannels = 0;
    std::vector<uint8_t, ZeroedPageAllocator<uint8_t>> mCodes;
};

inline float sampleValue(float value) { return value; }
inline float sampleValue(uint8_t code) { return dequantizeUnorm8(code); }

} // namespace meso
