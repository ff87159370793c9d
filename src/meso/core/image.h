// Image: a width × height grid of pixels with a fixed channel count, stored as linear float32,
// row-major, channels interleaved. Every map in meso (normal, height, displacement, AO, albedo)
// lives in this form while it is worked on; 8- and 16-bit forms exist only at file boundaries.
#pragma once

#include <meso/core/huge_pages.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace meso {

class Image {
public:
    Image() = default;
    // A zero-filled image. Width, height and channels must be positive (channels at most 4).
    Image(int width, int height, int channels);

    int width() const { return mWidth; }
    int height() const { return mHeight; }
    int channels() const { return mChannels; }
    bool empty() const { return mPixels.empty(); }
    size_t pixelCount() const { return size_t(mWidth) * size_t(mHeight); }

    float* data() { return mPixels.data(); }
    const float* data() const { return mPixels.data(); }
    std::span<float> values() { return mPixels; }
    std::span<const float> values() const { return mPixels; }

    // Row y as width × channels interleaved values.
    std::span<float> row(int y);
    std::span<const float> row(int y) const;

    float& at(int x, int y, int c) { return mPixels[index(x, y) + size_t(c)]; }
    float at(int x, int y, int c) const { return mPixels[index(x, y) + size_t(c)]; }
    float* pixel(int x, int y) { return mPixels.data() + index(x, y); }
    const float* pixel(int x, int y) const { return mPixels.data() + index(x, y); }

    // Channel c as a separate single-channel image (a copy).
    Image channel(int c) const;
    // Replaces channel c with the single-channel image `plane` of the same size.
    void setChannel(int c, const Image& plane);

    bool operator==(const Image& other) const = default;

private:
    size_t index(int x, int y) const {
        return (size_t(y) * size_t(mWidth) + size_t(x)) * size_t(mChannels);
    }

    int mWidth = 0;
    int mHeight = 0;
    int mChannels = 0;
    // Zero without a serial fill (huge_pages.h): the pass that writes a fresh map touches its
    // pages first, on all threads. Sized once, in the constructor.
    std::vector<float, ZeroedPageAllocator<float>> mPixels;
};

// sRGB transfer function (IEC 61966-2-1), for colour data only: never apply to normal, height
// or displacement maps, which are linear data.
float srgbToLinear(float encoded);
float linearToSrgb(float linear);

// The image with the sRGB curve applied to (encode) or undone on (decode) its first three
// channels; alpha stays linear. For colour data stored in integer files.
Image srgbEncoded(Image image);
Image srgbDecoded(Image image);

// Unsigned normalized integers: value = code / (2^bits - 1). Quantization rounds to nearest and
// clamps to [0, 1].
uint8_t quantizeUnorm8(float value);
uint16_t quantizeUnorm16(float value);
inline float dequantizeUnorm8(uint8_t code) { return float(code) * (1.0f / 255.0f); }
inline float dequantizeUnorm16(uint16_t code) { return float(code) * (1.0f / 65535.0f); }

// Whole-image conversions to and from interleaved 8/16-bit buffers (same channel layout).
// `srgb` applies the sRGB curve to the first three channels only (alpha stays linear).
std::vector<uint8_t> toUnorm8(const Image& image, bool srgb = false);
std::vector<uint16_t> toUnorm16(const Image& image, bool srgb = false);
Image fromUnorm8(std::span<const uint8_t> codes, int width, int height, int channels,
                 bool srgb = false);
Image fromUnorm16(std::span<const uint16_t> codes, int width, int height, int channels,
                  bool srgb = false);

} // namespace meso
