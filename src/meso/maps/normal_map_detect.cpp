#include <meso/maps/normal_map_detect.h>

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

NormalMapGuess guessNormalMap(const Image& image) {
    NormalMapGuess guess;
    if (image.empty() || image.channels() < 2) return guess;
    const int channels = image.channels();
    size_t unit = 0, positiveZ = 0;
    double sumZ = 0;
    const size_t n = image.pixelCount();
    for (size_t i = 0; i < n; ++i) {
        const float* p = image.data() + i * size_t(channels);
        const float x = 2 * p[0] - 1, y = 2 * p[1] - 1;
        const float z = channels >= 3 ? 2 * p[2] - 1 : std::sqrt(std::max(0.0f, 1 - x * x - y * y));
        const float len = std::sqrt(x * x + y * y + z * z);
        unit += std::abs(len - 1.0f) < 0.1f;
        positiveZ += z > 0.0f;
        sumZ += z;
    }
    guess.unitShare = double(unit) / double(n);
    guess.meanZ = sumZ / double(n);
    if (guess.unitShare < 0.9) return guess;
    guess.kind = double(positiveZ) / double(n) > 0.99 && guess.meanZ > 0.5
                     ? NormalMapKind::kTangentSpace
                     : NormalMapKind::kObjectSpace;
    return guess;
}

} // namespace meso
