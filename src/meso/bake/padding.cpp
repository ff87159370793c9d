// Ring-by-ring dilation (a breadth-first front over the 8-neighbourhood, as xNormal's and
// Blender's "margin" do in effect). Each ring touches only its front and the front's
// neighbours, so `full` costs O(W·H) and a few rings cost O(island perimeter). A ring's values
// depend only on texels filled before it, in a fixed neighbour order, so neither the order of
// the front nor the thread count changes a bit. The only whole-image memory is one bit per
// texel (queued or not) and the caller's mask: on virtual machines fresh memory costs more than
// the dilation itself.
#include <meso/bake/padding.h>

#include <meso/core/check.h>
#include <meso/core/parallel.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace meso {

namespace {

class Bits {
public:
    explicit Bits(size_t count) : mWords((count + 63) / 64, 0) {}
    bool testAndSet(size_t i) {
        const uint64_t bit = uint64_t(1) << (i % 64);
        const bool was = (mWords[i / 64] & bit) != 0;
        mWords[i / 64] |= bit;
        return was;
    }

private:
    std::vector<uint64_t> mWords;
};

// Calls visit(neighbour index) for the 8-neighbours of (x, y) inside the image, in row order.
template <class Visit>
void forNeighbours(int x, int y, int w, int h, Visit&& visit) {
    const int y0 = std::max(0, y - 1), y1 = std::min(h - 1, y + 1);
    const int x0 = std::max(0, x - 1), x1 = std::min(w - 1, x + 1);
    for (int ny = y0; ny <= y1; ++ny)
        for (int nx = x0; nx <= x1; ++nx)
            if (nx != x || ny != y) visit(size_t(ny) * size_t(w) + size_t(nx));
}

// The first front, in index order: empty texels with a filled 8-neighbour. Rows are scanned in
// parallel chunks whose lists are joined in order.
std::vector<uint32_t> firstFront(std::span<const uint8_t> filled, int w, int h) {
    constexpr size_t kRows = 64;
    std::vector<std::vector<uint32_t>> perChunk(chunkCount(size_t(h), kRows));
    parallelFor(size_t(h), kRows, [&](size_t begin, size_t end) {
        std::vector<uint32_t>& out = perChunk[begin / kRows];
        for (int y = int(begin); y < int(end); ++y) {
            const uint8_t* above = y > 0 ? &filled[size_t(y - 1) * size_t(w)] : nullptr;
            const uint8_t* row = &filled[size_t(y) * size_t(w)];
            const uint8_t* below = y + 1 < h ? &filled[size_t(y + 1) * size_t(w)] : nullptr;
            auto column = [&](int x) {
                return (above && above[x]) || row[x] || (below && below[x]);
            };
            for (int x = 0; x < w; ++x) {
                if (row[x]) continue;
                if ((x > 0 && column(x - 1)) || column(x) || (x + 1 < w && column(x + 1)))
                    out.push_back(uint32_t(size_t(y) * size_t(w) + size_t(x)));
            }
        }
    });
    std::vector<uint32_t> front;
    for (const auto& chunk : perChunk) front.insert(front.end(), chunk.begin(), chunk.end());
    return front;
}

} // namespace

void padImage(Image& image, std::span<uint8_t> filled, int rings, PadBlend blend) {
    MESO_CHECK(filled.size() == image.pixelCount(), "mask and image sizes differ");
    const int w = image.width(), h = image.height(), channels = image.channels();
    std::vector<uint32_t> front = firstFront(filled, w, h);
    Bits queued(filled.size());
    for (uint32_t t : front) queued.testAndSet(t);
    std::vector<uint32_t> next;
    for (int k = 1; !front.empty() && (rings == kPadFull || k <= rings); ++k) {
        // Ring k: the mean of the neighbours filled before it. Texels of this ring are still
        // unmarked in `filled` while it is computed, so writing in place is safe.
        parallelFor(front.size(), 4096, [&](size_t begin, size_t end) {
            for (size_t i = begin; i < end; ++i) {
                const size_t t = front[i];
                float sum[4] = {0, 0, 0, 0};
                int count = 0;
                forNeighbours(int(t % size_t(w)), int(t / size_t(w)), w, h, [&](size_t n) {
                    if (!filled[n] || (blend == PadBlend::kFirst && count > 0)) return;
                    const float* p = image.data() + n * size_t(channels);
                    for (int c = 0; c < channels; ++c) sum[c] += p[c];
                    ++count;
                });
                for (int c = 0; c < channels; ++c) sum[c] /= float(count);
                if (blend == PadBlend::kUnitVectors && channels >= 3) {
                    float n[3], length2 = 0;
                    for (int c = 0; c < 3; ++c) n[c] = 2 * sum[c] - 1, length2 += n[c] * n[c];
                    const float length = std::sqrt(length2);
                    if (length > 0)
                        for (int c = 0; c < 3; ++c) sum[c] = 0.5f * n[c] / length + 0.5f;
                }
                std::copy_n(sum, channels, image.data() + t * size_t(channels));
            }
        });
        for (uint32_t t : front) filled[t] = 1;
        next.clear();
        for (uint32_t t : front)
            forNeighbours(int(t % uint32_t(w)), int(t / uint32_t(w)), w, h, [&](size_t n) {
                if (!filled[n] && !queued.testAndSet(n)) next.push_back(uint32_t(n));
            });
        front.swap(next);
    }
}

} // namespace meso
