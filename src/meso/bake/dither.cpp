#include <meso/bake/dither.h>

#include <meso/core/parallel.h>

#include <algorithm>
#include <cmath>

namespace meso {

namespace {

// Bayer index of (x, y) in an 8×8 matrix, built by bit interleaving.
int bayer8(int x, int y) {
    int value = 0;
    for (int bit = 2; bit >= 0; --bit) {
        const int xb = (x >> (2 - bit)) & 1, yb = (y >> (2 - bit)) & 1;
        value |= ((xb ^ yb) << (2 * bit + 1)) | (yb << (2 * bit));
    }
    return value;
}

} // namespace

Image ditherTo8Bit(const Image& image) {
    Image out = image;
    ditherTo8BitInPlace(out);
    return out;
}

void ditherTo8BitInPlace(Image& out) {
    parallelFor(size_t(out.height()), 64, [&](size_t begin, size_t end) {
        for (int y = int(begin); y < int(end); ++y)
            for (int x = 0; x < out.width(); ++x) {
                const float threshold = (float(bayer8(x & 7, y & 7)) + 0.5f) / 64.0f;
                float* p = out.pixel(x, y);
                for (int c = 0; c < out.channels(); ++c) {
                    const float code =
                        std::clamp(std::floor(p[c] * 255.0f + threshold), 0.0f, 255.0f);
                    p[c] = code / 255.0f;
                }
            }
    });
}

} // namespace meso
