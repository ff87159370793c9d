// Random periodic waves as a bumpy material (see wave_normals.h).
#include <meso_support/filter/wave_normals.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace meso {

namespace {

struct Wave {
    double cyclesX, cyclesY, amplitude, phase;
};

std::vector<Wave> makeWaves(const WaveNormalOptions& o) {
    std::mt19937 rng(o.seed);
    std::uniform_int_distribution<int> cycles(o.minCycles, o.maxCycles);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double side = std::min(o.width, o.height);
    std::vector<Wave> waves;
    for (int i = 0; i < o.waves; ++i) {
        const int kx = cycles(rng) * (unit(rng) < 0.5 ? -1 : 1);
        const int ky = cycles(rng) / 4 * (unit(rng) < 0.5 ? -1 : 1); // mostly across x
        const double f = std::max(1.0, std::sqrt(double(kx * kx + ky * ky)));
        // Amplitude in texels so that the slope amplitude a · 2π f / side is o.slope.
        waves.push_back({double(kx), double(ky), o.slope * side / (2 * std::numbers::pi * f),
                         2 * std::numbers::pi * unit(rng)});
    }
    return waves;
}

} // namespace

DecodedNormals waveNormalMap(const WaveNormalOptions& options) {
    const std::vector<Wave> waves = makeWaves(options);
    const int width = std::max(options.width, 1), height = std::max(options.height, 1);
    DecodedNormals d;
    d.width = width, d.height = height;
    d.normals.resize(size_t(width) * size_t(height));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            double dx = 0, dy = 0;
            for (const Wave& w : waves) {
                const double kx = 2 * std::numbers::pi * w.cyclesX / width;
                const double ky = 2 * std::numbers::pi * w.cyclesY / height;
                const double c = std::cos(kx * (x + 0.5) + ky * (y + 0.5) + w.phase);
                dx += w.amplitude * kx * c, dy += w.amplitude * ky * c;
            }
            d.normals[size_t(y) * size_t(width) + size_t(x)] =
                glm::vec3(glm::normalize(glm::dvec3(-dx, -dy, 1.0)));
        }
    return d;
}

Image encodeNormalMap(const DecodedNormals& normals) {
    Image map(normals.width, normals.height, 3);
    for (size_t i = 0; i < normals.normals.size(); ++i)
        for (int k = 0; k < 3; ++k)
            map.data()[i * 3 + size_t(k)] = 0.5f + 0.5f * normals.normals[i][k];
    return map;
}

} // namespace meso
