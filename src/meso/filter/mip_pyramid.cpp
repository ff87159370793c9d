#include <meso/filter/mip_pyramid.h>

#include <meso/core/check.h>
#include <meso/core/parallel.h>

#include <algorithm>
#include <cmath>

namespace meso {

LevelSize mipLevelSize(int width, int height, int level) {
    MESO_CHECK(width > 0 && height > 0 && level >= 0, "sizes must be positive, level >= 0");
    const int shift = std::min(level, 30);
    return {std::max(1, width >> shift), std::max(1, height >> shift)};
}

int mipLevelCount(int width, int height) {
    MESO_CHECK(width > 0 && height > 0, "sizes must be positive");
    int levels = 1;
    for (int side = std::max(width, height); side > 1; side >>= 1) ++levels;
    return levels;
}

std::vector<std::vector<AxisTap>> areaTaps(int sourceSize, int destinationSize) {
    MESO_CHECK(destinationSize >= 1 && destinationSize <= sourceSize,
               "destination size must be in [1, source size]");
    std::vector<std::vector<AxisTap>> taps(static_cast<size_t>(destinationSize));
    // Work in units of 1 / destinationSize source texels so the interval ends are integers:
    // destination texel d covers [d * S, (d + 1) * S) where S = sourceSize, and source texel
    // s covers [s * D, (s + 1) * D) where D = destinationSize.
    const long long s = sourceSize, d = destinationSize;
    for (long long i = 0; i < d; ++i) {
        const long long begin = i * s, end = (i + 1) * s;
        for (long long j = begin / d; j * d < end; ++j) {
            const long long overlap = std::min(end, (j + 1) * d) - std::max(begin, j * d);
            if (overlap > 0)
                taps[size_t(i)].push_back({int(j), float(double(overlap) / double(s))});
        }
    }
    return taps;
}

std::vector<float> downsampleArea(std::span<const float> source, int width, int height,
                                  int channels, int destinationWidth, int destinationHeight) {
    MESO_CHECK(channels > 0, "channel count must be positive");
    MESO_CHECK(source.size() == size_t(width) * size_t(height) * size_t(channels),
               "source size must be width * height * channels");
    const auto tapsX = areaTaps(width, destinationWidth);
    const auto tapsY = areaTaps(height, destinationHeight);
    std::vector<float> result(size_t(destinationWidth) * size_t(destinationHeight) *
                              size_t(channels));
    const size_t c = size_t(channels);
    parallelFor(size_t(destinationHeight), 8, [&](size_t begin, size_t end) {
        std::vector<double> accumulator(c);
        for (size_t y = begin; y < end; ++y) {
            for (int x = 0; x < destinationWidth; ++x) {
                std::fill(accumulator.begin(), accumulator.end(), 0.0);
                for (const AxisTap& ty : tapsY[y])
                    for (const AxisTap& tx : tapsX[size_t(x)]) {
                        const double w = double(ty.weight) * double(tx.weight);
                        const float* p =
                            source.data() +
                            (size_t(ty.source) * size_t(width) + size_t(tx.source)) * c;
                        for (size_t k = 0; k < c; ++k) accumulator[k] += w * double(p[k]);
                    }
                float* out = result.data() + (y * size_t(destinationWidth) + size_t(x)) * c;
                for (size_t k = 0; k < c; ++k) out[k] = float(accumulator[k]);
            }
        }
    });
    return result;
}

Image downsampleToNextLevel(const Image& image) {
    MESO_CHECK(!image.empty(), "image must not be empty");
    const LevelSize next = mipLevelSize(image.width(), image.height(), 1);
    const std::vector<float> values = downsampleArea(image.values(), image.width(), image.height(),
                                                     image.channels(), next.width, next.height);
    Image result(next.width, next.height, image.channels());
    std::copy(values.begin(), values.end(), result.data());
    return result;
}

} // namespace meso
