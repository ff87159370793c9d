#include <meso/core/image.h>

#include <meso/core/check.h>
#include <meso/core/huge_pages.h>

#include <algorithm>
#include <cmath>

namespace meso {

Image::Image(int width, int height, int channels)
    : mWidth(width), mHeight(height), mChannels(channels) {
    MESO_CHECK(width > 0 && height > 0, "image size must be positive");
    MESO_CHECK(channels >= 1 && channels <= 4, "image channel count must be 1 to 4");
    mPixels.resize(size_t(width) * size_t(height) * size_t(channels)); // zero, nothing written
}

std::span<float> Image::row(int y) {
    return {mPixels.data() + index(0, y), size_t(mWidth) * size_t(mChannels)};
}

std::span<const float> Image::row(int y) const {
    return {mPixels.data() + index(0, y), size_t(mWidth) * size_t(mChannels)};
}

Image Image::channel(int c) const {
    MESO_CHECK(c >= 0 && c < mChannels, "channel index out of range");
    Image plane(mWidth, mHeight, 1);
    for (size_t i = 0, n = pixelCount(); i < n; ++i)
        plane.mPixels[i] = mPixels[i * size_t(mChannels) + size_t(c)];
    return plane;
}

void Image::setChannel(int c, const Image& plane) {
    MESO_CHECK(c >= 0 && c < mChannels, "channel index out of range");
    MESO_CHECK(plane.mWidth == mWidth && plane.mHeight == mHeight && plane.mChannels == 1,
               "plane must be a single-channel image of the same size");
    for (size_t i = 0, n = pixelCount(); i < n; ++i)
        mPixels[i * size_t(mChannels) + size_t(c)] = plane.mPixels[i];
}

float srgbToLinear(float encoded) {
    if (encoded <= 0.04045f) return encoded / 12.92f;
    return std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float linear) {
    if (linear <= 0.0031308f) return linear * 12.92f;
    return 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

// NaN fails both comparisons and maps to code 0.
namespace {

Image withCurve(Image image, float (*curve)(float)) {
    const size_t channels = size_t(image.channels()), colour = std::min<size_t>(channels, 3);
    float* data = image.data();
    for (size_t i = 0, n = image.pixelCount(); i < n; ++i)
        for (size_t c = 0; c < colour; ++c) data[i * channels + c] = curve(data[i * channels + c]);
    return image;
}

} // namespace

Image srgbEncoded(Image image) { return withCurve(std::move(image), linearToSrgb); }
Image srgbDecoded(Image image) { return withCurve(std::move(image), srgbToLinear); }

uint8_t quantizeUnorm8(float value) {
    if (!(value > 0.0f)) return 0;
    if (value >= 1.0f) return 255;
    return uint8_t(value * 255.0f + 0.5f);
}

uint16_t quantizeUnorm16(float value) {
    if (!(value > 0.0f)) return 0;
    if (value >= 1.0f) return 65535;
    return uint16_t(value * 65535.0f + 0.5f);
}

namespace {

template <class Code, class Quantize>
std::vector<Code> toUnorm(const Image& image, bool srgb, Quantize quantize) {
    const int channels = image.channels();
    std::vector<Code> codes(image.values().size());
    const float* src = image.data();
    for (size_t i = 0; i < codes.size(); ++i) {
        const bool colour = srgb && int(i % size_t(channels)) < 3;
        codes[i] = quantize(colour ? linearToSrgb(src[i]) : src[i]);
    }
    return codes;
}

template <class Code>
Image fromUnorm(std::span<const Code> codes, int width, int height, int channels, bool srgb,
                float scale) {
    Image image(width, height, channels);
    MESO_CHECK(codes.size() == image.values().size(), "code buffer size must match the image");
    float* dst = image.data();
    for (size_t i = 0; i < codes.size(); ++i) {
        const float v = float(codes[i]) * scale;
        const bool colour = srgb && int(i % size_t(channels)) < 3;
        dst[i] = colour ? srgbToLinear(v) : v;
    }
    return image;
}

} // namespace

std::vector<uint8_t> toUnorm8(const Image& image, bool srgb) {
    return toUnorm<uint8_t>(image, srgb, quantizeUnorm8);
}

std::vector<uint16_t> toUnorm16(const Image& image, bool srgb) {
    return toUnorm<uint16_t>(image, srgb, quantizeUnorm16);
}

Image fromUnorm8(std::span<const uint8_t> codes, int width, int height, int channels, bool srgb) {
    return fromUnorm(codes, width, height, channels, srgb, 1.0f / 255.0f);
}

Image fromUnorm16(std::span<const uint16_t> codes, int width, int height, int channels, bool srgb) {
    return fromUnorm(codes, width, height, channels, srgb, 1.0f / 65535.0f);
}

} // namespace meso
