#include <meso_support/maps/texture_bench.h>

#include <meso/io/image/image_io.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace meso {

Image bricksWithGrain(const std::string& sourceDir, int size) {
    const Image bricks = readImageOrExit(sourceDir + "/data/sample/bricks_height.png");
    Image h(size, size, 1);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const int bx = (x * 4 * bricks.width() / size) % bricks.width();
            const int by = (y * 4 * bricks.height() / size) % bricks.height();
            h.at(x, y, 0) =
                float(bricks.at(bx, by, 0) + 0.02 * std::sin(x * 0.9) * std::sin(y * 1.3));
        }
    return h;
}

double psnr(const Image& a, const Image& b, int first, int count) {
    double sum = 0;
    for (size_t i = 0; i < a.pixelCount(); ++i)
        for (int c = first; c < first + count; ++c) {
            const double d = double(a.data()[i * size_t(a.channels()) + size_t(c)]) -
                             b.data()[i * size_t(b.channels()) + size_t(c)];
            sum += d * d;
        }
    return 10 * std::log10(1.0 / std::max(sum / double(a.pixelCount() * size_t(count)), 1e-20));
}

Image readImageOrExit(const std::string& path) {
    Result<LoadedImage> loaded = readImage(path);
    if (!loaded) {
        std::fprintf(stderr, "error: %s\n", loaded.error().message().c_str());
        std::exit(1);
    }
    return std::move(loaded->image);
}

} // namespace meso
