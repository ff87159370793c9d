#include <meso/maps/normal_map_detect.h>

#include <meso/core/normal_codes.h>
#include <meso/core/parallel.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>
#include <vector>

namespace meso {

const char* toString(NormalMapKind kind) {
    switch (kind) {
    case NormalMapKind::kTangentSpace: return "tangent-space normal map";
    case NormalMapKind::kObjectSpace: return "object-space normal map";
    case NormalMapKind::kNotNormalMap: break;
    }
    return "not a normal map";
}

const char* toString(GreenConvention green) {
    switch (green) {
    case GreenConvention::kOpenGl: return "gl";
    case GreenConvention::kDirectX: return "dx";
    case GreenConvention::kUnknown: break;
    }
    return "unknown";
}

namespace {

// The slopes −n_x/n_z and n_y/n_z of the codes at (x, y) read as +y (OpenGL), clamped at 16 as
// normal2height's gradient is: the same floats integrabilityResidual() computes.
struct Slope {
    float x, y;
};

// Maps of more than 2²⁰ texels are judged on every other chunk of rows (bands of 16 or more):
// still over half a million texels, and half the time on the maps that take long.
template <class Codes>
bool sampled(const Codes& codes, size_t chunk) {
    return codes.pixelCount() <= (size_t(1) << 20) || chunk % 2 == 0;
}

template <class Codes>
inline Slope slopeAt(const Codes& codes, int x, int y) {
    const glm::vec3 n = rgbCodeVector(codes.pixel(x, y), codes.channels());
    const float z = std::max(n.z, 1e-6f);
    return {std::clamp(-n.x / z, -16.0f, 16.0f), std::clamp(n.y / z, -16.0f, 16.0f)};
}

// For 8-bit codes with a stored z, every quotient slopeAt() divides out, by (z code, x or y
// code): the same float operations, so the same bits, for a load in place of a division.
class SlopeTable {
public:
    SlopeTable() : mRatio(256 * 256) {
        for (int b = 0; b < 256; ++b)
            for (int c = 0; c < 256; ++c) {
                const float v = 2 * sampleValue(uint8_t(c)) - 1;
                const float z = std::max(2 * sampleValue(uint8_t(b)) - 1, 1e-6f);
                mRatio[size_t(b) * 256 + size_t(c)] = v / z;
            }
    }
    Slope at(const uint8_t* p) const {
        const float* row = mRatio.data() + size_t(p[2]) * 256;
        return {std::clamp(-row[p[0]], -16.0f, 16.0f), std::clamp(row[p[1]], -16.0f, 16.0f)};
    }

private:
    std::vector<float> mRatio;
};

// The green channel's convention from the curl of the implied gradient field. Read with the
// right convention, a tangent-space normal map is the gradient of a height field, whose curl
// ∂g_y/∂x − ∂g_x/∂y vanishes; read with the wrong one, g_y changes sign and the curl becomes
// −2·∂²h/∂x∂y. Of the two readings, the one with the smaller RMS curl wins; the confidence is
// how much smaller, (c_wrong − c_right) / (c_wrong + c_right). Maps without mixed derivatives
// (flat, a ramp, h = f(x) + g(y)) give equal curls and confidence 0.
//
// Both readings come from one pass over the codes, with no image of slopes: flipping g_y only
// negates ∂g_y/∂x, so with a = ∂g_y/∂x and b = ∂g_x/∂y the curls are a − b and −a − b. Up to
// 2²⁰ texels the sums (per 16-row chunk, combined in order) are exactly those
// integrabilityResidual() makes for each reading; larger maps sample every other chunk.
template <class Codes>
void guessGreenConvention(const Codes& codes, NormalMapGuess& guess) {
    const int w = codes.width(), h = codes.height();
    const size_t grain = 16;
    struct Sums {
        double slope2 = 0, texels = 0, curlGl2 = 0, curlDx2 = 0, inside = 0;
    };
    std::vector<Sums> partial(chunkCount(size_t(h), grain));
    std::optional<SlopeTable> table;
    if constexpr (std::is_same_v<Codes, CodeImage8>)
        if (codes.channels() >= 3 && codes.pixelCount() >= (size_t(1) << 16)) table.emplace();
    parallelFor(size_t(h), grain, [&](size_t begin, size_t end) {
        if (!sampled(codes, begin / grain)) return;
        Sums& s = partial[begin / grain];
        // Three rows of slopes, y − 1 to y + 1, rolled down the chunk (small enough to stay
        // in the cache and off the page-fault path that chunk-sized buffers would take).
        std::vector<Slope> rows(3 * size_t(w));
        const auto fill = [&](int y) {
            if (y < 0 || y >= h) return;
            Slope* row = rows.data() + size_t(y % 3) * size_t(w);
            if constexpr (std::is_same_v<Codes, CodeImage8>) {
                if (table) {
                    for (int x = 0; x < w; ++x) row[x] = table->at(codes.pixel(x, y));
                    return;
                }
            }
            for (int x = 0; x < w; ++x) row[x] = slopeAt(codes, x, y);
        };
        fill(int(begin) - 1);
        fill(int(begin));
        const auto at = [&](int x, int y) { return rows[size_t(y % 3) * size_t(w) + size_t(x)]; };
        for (size_t yy = begin; yy < end; ++yy) {
            const int y = int(yy);
            fill(y + 1);
            for (int x = 0; x < w; ++x) {
                const Slope g = at(x, y);
                s.slope2 += double(g.x) * g.x + double(g.y) * g.y;
                s.texels += 1;
                if (!(x > 0 && x + 1 < w && y > 0 && y + 1 < h)) continue;
                const double a = 0.5 * (double(at(x + 1, y).y) - at(x - 1, y).y);
                const double b = 0.5 * (double(at(x, y + 1).x) - at(x, y - 1).x);
                s.curlGl2 += (a - b) * (a - b);
                s.curlDx2 += (-a - b) * (-a - b);
                s.inside += 1;
            }
        }
    });
    Sums total;
    for (const Sums& s : partial) {
        total.slope2 += s.slope2, total.texels += s.texels, total.curlGl2 += s.curlGl2;
        total.curlDx2 += s.curlDx2, total.inside += s.inside;
    }
    const double slopeRms = total.texels > 0 ? std::sqrt(total.slope2 / total.texels) : 0.0;
    const auto residual = [&](double curl2) {
        const double curlRms = total.inside > 0 ? std::sqrt(curl2 / total.inside) : 0.0;
        return slopeRms > 0 ? curlRms / slopeRms : 0.0;
    };
    const double gl = residual(total.curlGl2), dx = residual(total.curlDx2);
    if (!(gl + dx > 1e-9)) return;
    guess.green = gl <= dx ? GreenConvention::kOpenGl : GreenConvention::kDirectX;
    guess.greenConfidence = std::abs(dx - gl) / (dx + gl);
    if (guess.greenConfidence < kMinGreenConfidence) guess.green = GreenConvention::kUnknown;
}

} // namespace

namespace {

template <class Sample>
bool sameTexel(const Sample* a, const Sample* b, int channels) {
    for (int c = 0; c < std::min(channels, 3); ++c)
        if (a[c] != b[c]) return false;
    return true;
}

// The background texel's value, or nullptr: of the corner texels' values the most common one,
// if it fills at least 1% of the map and decodes to no unit vector (a normal map's texels do).
template <class Codes>
auto backgroundTexel(const Codes& image) -> decltype(image.data()) {
    const int w = image.width(), h = image.height(), channels = image.channels();
    using Texel = decltype(image.data());
    const Texel corners[4] = {image.pixel(0, 0), image.pixel(w - 1, 0), image.pixel(0, h - 1),
                              image.pixel(w - 1, h - 1)};
    Texel best = nullptr;
    size_t bestCount = 0;
    for (const auto* candidate : corners) {
        if (std::abs(glm::length(rgbCodeVector(candidate, channels)) - 1.0f) < 0.1f) continue;
        size_t count = 0;
        for (size_t i = 0, n = image.pixelCount(); i < n; ++i)
            count += sameTexel(image.data() + i * size_t(channels), candidate, channels);
        if (count > bestCount) best = candidate, bestCount = count;
    }
    return bestCount * 100 >= image.pixelCount() ? best : nullptr;
}

template <class Codes>
NormalMapGuess guessOf(const Codes& image) {
    NormalMapGuess guess;
    if (image.empty() || image.channels() < 2) return guess;
    const int channels = image.channels();
    const auto* background = backgroundTexel(image);
    struct Counts {
        size_t texels = 0, content = 0, unit = 0, positiveZ = 0;
        double sumZ = 0;
    };
    const size_t n = image.pixelCount(), grain = size_t(1) << 16;
    std::vector<Counts> partial(chunkCount(n, grain));
    parallelFor(n, grain, [&](size_t begin, size_t end) {
        if (!sampled(image, begin / grain)) return;
        Counts& c = partial[begin / grain];
        c.texels = end - begin;
        for (size_t i = begin; i < end; ++i) {
            const auto* p = image.data() + i * size_t(channels);
            if (background && sameTexel(p, background, channels)) continue;
            const glm::vec3 v = rgbCodeVector(p, channels);
            ++c.content;
            c.unit += std::abs(glm::length(v) - 1.0f) < 0.1f;
            c.positiveZ += v.z > 0.0f;
            c.sumZ += v.z;
        }
    });
    size_t texels = 0, content = 0, unit = 0, positiveZ = 0;
    double sumZ = 0;
    for (const Counts& c : partial) {
        texels += c.texels, content += c.content, unit += c.unit, positiveZ += c.positiveZ;
        sumZ += c.sumZ;
    }
    guess.contentShare = double(content) / double(texels);
    if (content == 0) return guess;
    guess.unitShare = double(unit) / double(content);
    guess.meanZ = sumZ / double(content);
    if (guess.unitShare < 0.9) return guess;
    guess.kind = double(positiveZ) / double(content) > 0.99 && guess.meanZ > 0.5
                     ? NormalMapKind::kTangentSpace
                     : NormalMapKind::kObjectSpace;
    if (guess.kind != NormalMapKind::kTangentSpace) return guess;
    guessGreenConvention(image, guess);
    return guess;
}

} // namespace

NormalMapGuess guessNormalMap(const Image& image) { return guessOf(image); }
NormalMapGuess guessNormalMap(const CodeImage8& codes) { return guessOf(codes); }

} // namespace meso
