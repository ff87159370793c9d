// Ring-by-ring dilation (a breadth-first front over the 8-neighbourhood, as xNormal's and
// Blender's "margin" do in effect): each pass touches only the front, so `full` costs O(W·H).
#include <meso/bake/padding.h>

#include <meso/core/check.h>
#include <meso/core/parallel.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace meso {

void padImage(Image& image, std::span<uint8_t> filled, int rings, bool unitVectors) {
    MESO_CHECK(filled.size() == image.pixelCount(), "mask and image sizes differ");
    const int w = image.width(), h = image.height(), channels = image.channels();
    // ring[t]: 0 island, k ring k, -1 empty.
    std::vector<int32_t> ring(filled.size(), -1);
    std::vector<uint32_t> front;
    for (size_t t = 0; t < filled.size(); ++t)
        if (filled[t]) ring[t] = 0;
    // The first front: empty texels next to an island.
    auto forNeighbours = [&](size_t t, auto&& visit) {
        const int x = int(t % size_t(w)), y = int(t / size_t(w));
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                if (!dx && !dy) continue;
                const int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                visit(size_t(ny) * size_t(w) + size_t(nx));
            }
    };
    std::vector<uint8_t> queued(filled.size(), 0);
    for (size_t t = 0; t < filled.size(); ++t)
        if (ring[t] == 0)
            forNeighbours(t, [&](size_t n) {
                if (ring[n] < 0 && !queued[n]) queued[n] = 1, front.push_back(uint32_t(n));
            });
    std::vector<float> values;
    for (int k = 1; !front.empty() && (rings == kPadFull || k <= rings); ++k) {
        // Deterministic order: the front sorted by texel index.
        std::sort(front.begin(), front.end());
        values.assign(front.size() * size_t(channels), 0.0f);
        parallelFor(front.size(), 4096, [&](size_t begin, size_t end) {
            for (size_t i = begin; i < end; ++i) {
                float* v = &values[i * size_t(channels)];
                int count = 0;
                forNeighbours(front[i], [&](size_t n) {
                    if (ring[n] < 0 || ring[n] >= k) return;
                    const float* p = image.data() + n * size_t(channels);
                    for (int c = 0; c < channels; ++c) v[c] += p[c];
                    ++count;
                });
                for (int c = 0; c < channels; ++c) v[c] /= float(count);
                if (unitVectors && channels >= 3) {
                    float n[3], length2 = 0;
                    for (int c = 0; c < 3; ++c) n[c] = 2 * v[c] - 1, length2 += n[c] * n[c];
                    const float length = std::sqrt(length2);
                    if (length > 0)
                        for (int c = 0; c < 3; ++c) v[c] = 0.5f * n[c] / length + 0.5f;
                }
            }
        });
        std::vector<uint32_t> next;
        for (size_t i = 0; i < front.size(); ++i) {
            const size_t t = front[i];
            std::copy_n(&values[i * size_t(channels)], channels,
                        image.data() + t * size_t(channels));
            ring[t] = k;
            filled[t] = 1;
        }
        for (uint32_t t : front)
            forNeighbours(t, [&](size_t n) {
                if (ring[n] < 0 && !queued[n]) queued[n] = 1, next.push_back(uint32_t(n));
            });
        front.swap(next);
    }
}

} // namespace meso
