// Ordered (Bayer 1973) and blue-noise (Ulichney 1993, void-and-cluster) dither thresholds.
#include <meso/maps/dither.h>

#include <meso/core/parallel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace meso {

namespace {

constexpr int kBayerSize = 8;

// Bayer index matrix M_{2n} = [4M, 4M+2; 4M+3, 4M+1], written as bit interleaving.
std::array<uint8_t, kBayerSize * kBayerSize> makeBayer() {
    std::array<uint8_t, kBayerSize * kBayerSize> m{};
    for (int y = 0; y < kBayerSize; ++y)
        for (int x = 0; x < kBayerSize; ++x) {
            int value = 0;
            // The lowest coordinate bit decides the highest pair of index bits.
            for (int level = 0; level < 3; ++level) {
                const int bx = (x >> level) & 1, by = (y >> level) & 1;
                value |= (((bx ^ by) << 1) | by) << (2 * (2 - level));
            }
            m[size_t(y * kBayerSize + x)] = uint8_t(value);
        }
    return m;
}

// Void-and-cluster on a torus. Energy of texel q = Σ over set pixels p of exp(−d²/2σ²) with
// toroidal distance d; the tightest cluster is the set pixel with most energy, the largest
// void the empty pixel with least. The energy field is updated incrementally (one Gaussian
// splat per change), so building the 64×64 mask costs 4096 · 2 · 4096 operations.
class VoidAndCluster {
public:
    explicit VoidAndCluster(int size) : mSize(size), mEnergy(size_t(size * size)) {
        const double sigma = 1.5;
        mKernel.resize(size_t(size * size));
        for (int dy = 0; dy < size; ++dy)
            for (int dx = 0; dx < size; ++dx) {
                const int tx = std::min(dx, size - dx), ty = std::min(dy, size - dy);
                mKernel[size_t(dy * size + dx)] =
                    float(std::exp(-double(tx * tx + ty * ty) / (2 * sigma * sigma)));
            }
        mSet.assign(size_t(size * size), 0);
    }

    void toggle(int index, bool on) {
        mSet[size_t(index)] = on;
        const int px = index % mSize, py = index / mSize;
        const float sign = on ? 1.0f : -1.0f;
        for (int y = 0; y < mSize; ++y) {
            const int dy = (y - py + mSize) % mSize;
            for (int x = 0; x < mSize; ++x) {
                const int dx = (x - px + mSize) % mSize;
                mEnergy[size_t(y * mSize + x)] += sign * mKernel[size_t(dy * mSize + dx)];
            }
        }
    }

    // Ties go to the lowest index, which keeps the result deterministic.
    int tightestCluster() const { return extreme(true); }
    int largestVoid() const { return extreme(false); }
    bool isSet(int index) const { return mSet[size_t(index)] != 0; }

private:
    int extreme(bool cluster) const {
        int best = -1;
        for (int i = 0; i < mSize * mSize; ++i) {
            if (bool(mSet[size_t(i)]) != cluster) continue;
            if (best < 0 || (cluster ? mEnergy[size_t(i)] > mEnergy[size_t(best)]
                                     : mEnergy[size_t(i)] < mEnergy[size_t(best)]))
                best = i;
        }
        return best;
    }

    int mSize;
    std::vector<float> mEnergy;
    std::vector<float> mKernel;
    std::vector<uint8_t> mSet;
};

std::vector<uint16_t> makeBlueNoise() {
    const int size = kBlueNoiseSize, count = size * size;
    std::vector<uint16_t> rank(size_t(count), 0);
    // Initial binary pattern: ~10% of the pixels from a fixed LCG, then relaxed until the
    // tightest cluster's removal creates the largest void (Ulichney's step 1).
    VoidAndCluster pattern(size);
    uint32_t state = 12345u;
    int ones = 0;
    const int initial = count / 10;
    while (ones < initial) {
        state = state * 1664525u + 1013904223u;
        const int i = int((state >> 8) % uint32_t(count));
        if (!pattern.isSet(i)) pattern.toggle(i, true), ++ones;
    }
    for (int iteration = 0; iteration < 4 * count; ++iteration) {
        const int cluster = pattern.tightestCluster();
        pattern.toggle(cluster, false);
        const int hole = pattern.largestVoid();
        pattern.toggle(hole, true);
        if (hole == cluster) break;
    }
    // Phase 1: remove tightest clusters from a copy, ranking them ones−1 down to 0.
    {
        VoidAndCluster phase(size);
        for (int i = 0; i < count; ++i)
            if (pattern.isSet(i)) phase.toggle(i, true);
        for (int r = ones - 1; r >= 0; --r) {
            const int cluster = phase.tightestCluster();
            phase.toggle(cluster, false);
            rank[size_t(cluster)] = uint16_t(r);
        }
    }
    // Phases 2 and 3: fill the largest voids, ranking them ones .. count−1.
    for (int r = ones; r < count; ++r) {
        const int hole = pattern.largestVoid();
        pattern.toggle(hole, true);
        rank[size_t(hole)] = uint16_t(r);
    }
    return rank;
}

} // namespace

std::span<const uint16_t> blueNoiseRanks() {
    static const std::vector<uint16_t> kRanks = makeBlueNoise();
    return kRanks;
}

float ditherThreshold(Dither dither, int x, int y, int channel) {
    switch (dither) {
    case Dither::kNone: return 0.5f;
    case Dither::kOrdered: {
        static const auto kBayer = makeBayer();
        const int bx = (x + 3 * channel) & (kBayerSize - 1);
        const int by = (y + 5 * channel) & (kBayerSize - 1);
        return (float(kBayer[size_t(by * kBayerSize + bx)]) + 0.5f) /
               float(kBayerSize * kBayerSize);
    }
    case Dither::kBlueNoise: {
        const std::span<const uint16_t> ranks = blueNoiseRanks();
        const int bx = (x + 19 * channel) & (kBlueNoiseSize - 1);
        const int by = (y + 41 * channel) & (kBlueNoiseSize - 1);
        return (float(ranks[size_t(by * kBlueNoiseSize + bx)]) + 0.5f) /
               float(kBlueNoiseSize * kBlueNoiseSize);
    }
    }
    return 0.5f;
}

std::optional<Dither> parseDither(std::string_view name) {
    if (name == "none") return Dither::kNone;
    if (name == "ordered") return Dither::kOrdered;
    if (name == "blue-noise") return Dither::kBlueNoise;
    return std::nullopt;
}

const char* toString(Dither dither) {
    switch (dither) {
    case Dither::kOrdered: return "ordered";
    case Dither::kBlueNoise: return "blue-noise";
    case Dither::kNone: break;
    }
    return "none";
}

Image ditheredTo8Bit(Image image, Dither dither) {
    // Every pattern tiles with a period dividing 64: one row of thresholds per channel.
    constexpr int kPeriod = 64;
    static_assert(kPeriod % kBlueNoiseSize == 0 && kPeriod % 8 == 0);
    const int width = image.width(), channels = image.channels();
    parallelFor(size_t(image.height()), 16, [&](size_t begin, size_t end) {
        std::vector<float> thresholds(size_t(kPeriod * channels));
        for (int y = int(begin); y < int(end); ++y) {
            for (int x = 0; x < kPeriod; ++x)
                for (int c = 0; c < channels; ++c)
                    thresholds[size_t(x * channels + c)] = ditherThreshold(dither, x, y, c);
            float* row = image.pixel(0, y);
            for (int x = 0; x < width; ++x) {
                const float* t = &thresholds[size_t((x % kPeriod) * channels)];
                for (int c = 0; c < channels; ++c) {
                    float& v = row[size_t(x * channels + c)];
                    v = std::clamp(std::floor(v * 255.0f + t[c]), 0.0f, 255.0f) / 255.0f;
                }
            }
        }
    });
    return image;
}

} // namespace meso
