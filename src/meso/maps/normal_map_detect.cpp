#include <meso/maps/normal_map_detect.h>

#include <meso/maps/normal_to_height.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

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

// The green channel's convention from the curl of the implied gradient field. Read with the
// right convention, a tangent-space normal map is the gradient of a height field, whose curl
// ∂g_y/∂x − ∂g_x/∂y vanishes; read with the wrong one, g_y changes sign and the curl becomes
// −2·∂²h/∂x∂y. Of the two readings, the one with the smaller RMS curl wins; the confidence is
// how much smaller, (c_wrong − c_right) / (c_wrong + c_right). Maps without mixed derivatives
// (flat, a ramp, h = f(x) + g(y)) give equal curls and confidence 0.
void guessGreenConvention(const Image& image, NormalMapGuess& guess) {
    const int channels = image.channels();
    Image normals(image.width(), image.height(), 3);
    for (size_t i = 0, n = image.pixelCount(); i < n; ++i) {
        const float* p = image.data() + i * size_t(channels);
        const float x = 2 * p[0] - 1, y = 2 * p[1] - 1;
        const float z = channels >= 3 ? 2 * p[2] - 1 : std::sqrt(std::max(0.0f, 1 - x * x - y * y));
        float* q = normals.data() + 3 * i;
        q[0] = x, q[1] = y, q[2] = z;
    }
    const double gl = integrabilityResidual(normals, GreenConvention::kOpenGl, false);
    const double dx = integrabilityResidual(normals, GreenConvention::kDirectX, false);
    if (!(gl + dx > 1e-9)) return;
    guess.green = gl <= dx ? GreenConvention::kOpenGl : GreenConvention::kDirectX;
    guess.greenConfidence = std::abs(dx - gl) / (dx + gl);
    if (guess.greenConfidence < kMinGreenConfidence) guess.green = GreenConvention::kUnknown;
}

} // namespace

namespace {

glm::vec3 decodedTexel(const float* p, int channels) {
    const float x = 2 * p[0] - 1, y = 2 * p[1] - 1;
    const float z = channels >= 3 ? 2 * p[2] - 1 : std::sqrt(std::max(0.0f, 1 - x * x - y * y));
    return {x, y, z};
}

bool sameTexel(const float* a, const float* b, int channels) {
    for (int c = 0; c < std::min(channels, 3); ++c)
        if (a[c] != b[c]) return false;
    return true;
}

// The background texel's value, or nullptr: of the corner texels' values the most common one,
// if it fills at least 1% of the map and decodes to no unit vector (a normal map's texels do).
const float* backgroundTexel(const Image& image) {
    const int w = image.width(), h = image.height(), channels = image.channels();
    const float* corners[4] = {image.pixel(0, 0), image.pixel(w - 1, 0), image.pixel(0, h - 1),
                               image.pixel(w - 1, h - 1)};
    const float* best = nullptr;
    size_t bestCount = 0;
    for (const float* candidate : corners) {
        if (std::abs(glm::length(decodedTexel(candidate, channels)) - 1.0f) < 0.1f) continue;
        size_t count = 0;
        for (size_t i = 0, n = image.pixelCount(); i < n; ++i)
            count += sameTexel(image.data() + i * size_t(channels), candidate, channels);
        if (count > bestCount) best = candidate, bestCount = count;
    }
    return bestCount * 100 >= image.pixelCount() ? best : nullptr;
}

} // namespace

NormalMapGuess guessNormalMap(const Image& image) {
    NormalMapGuess guess;
    if (image.empty() || image.channels() < 2) return guess;
    const int channels = image.channels();
    const float* background = backgroundTexel(image);
    size_t content = 0, unit = 0, positiveZ = 0;
    double sumZ = 0;
    const size_t n = image.pixelCount();
    for (size_t i = 0; i < n; ++i) {
        const float* p = image.data() + i * size_t(channels);
        if (background && sameTexel(p, background, channels)) continue;
        const glm::vec3 v = decodedTexel(p, channels);
        ++content;
        unit += std::abs(glm::length(v) - 1.0f) < 0.1f;
        positiveZ += v.z > 0.0f;
        sumZ += v.z;
    }
    guess.contentShare = double(content) / double(n);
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

} // namespace meso
