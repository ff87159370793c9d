#include <meso_support/displace/test_height_maps.h>

#include <meso/core/check.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace meso {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// A hash of integer lattice coordinates to [0, 1), periodic in `period`.
float latticeHash(int x, int y, int period) {
    uint32_t ux = uint32_t(((x % period) + period) % period);
    uint32_t uy = uint32_t(((y % period) + period) % period);
    uint32_t h = ux * 0x8da6b343u ^ uy * 0xd8163841u ^ 0x9e3779b9u;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return float(h >> 8) * (1.0f / 16777216.0f);
}

// Periodic value noise with smoothstep interpolation; `cells` lattice cells per tile.
float valueNoise(float u, float v, int cells) {
    float x = u * float(cells), y = v * float(cells);
    int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    float fx = x - float(x0), fy = y - float(y0);
    fx = fx * fx * (3.0f - 2.0f * fx);
    fy = fy * fy * (3.0f - 2.0f * fy);
    float a = latticeHash(x0, y0, cells), b = latticeHash(x0 + 1, y0, cells);
    float c = latticeHash(x0, y0 + 1, cells), d = latticeHash(x0 + 1, y0 + 1, cells);
    return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy;
}

float bumps(float u, float v) {
    float value = 0.25f * (1.0f - std::cos(2 * kPi * 4 * u)) * (1.0f - std::cos(2 * kPi * 4 * v));
    return std::clamp(value, 0.0f, 1.0f);
}

float step(int x, int size) { return (x >= size / 2 && x < size * 7 / 8) ? 1.0f : 0.0f; }

float spikes(int x, int y, int size) {
    const float spacing = float(size) / 8.0f;
    const float radius = 1.5f;
    float cx = std::fmod(float(x) + 0.5f, spacing) - spacing * 0.5f;
    float cy = std::fmod(float(y) + 0.5f, spacing) - spacing * 0.5f;
    float r = std::sqrt(cx * cx + cy * cy);
    return std::max(0.0f, 1.0f - r / radius);
}

float bricks(float u, float v) {
    // 4 rows of 2 bricks per tile, every other row shifted by half a brick.
    const float rows = 4.0f, columns = 2.0f, mortar = 0.04f;
    float row = std::floor(v * rows);
    float shifted = u * columns + (std::fmod(row, 2.0f) == 1.0f ? 0.5f : 0.0f);
    float fu = shifted - std::floor(shifted), fv = v * rows - row;
    float edge = std::min({fu * 2.0f, (1 - fu) * 2.0f, fv, 1 - fv}); // in brick heights
    if (edge < mortar) return 0.2f + 0.05f * valueNoise(u, v, 64);
    float bevel = std::min(1.0f, (edge - mortar) / 0.06f);
    float rough = 0.7f * valueNoise(u, v, 16) + 0.3f * valueNoise(u, v, 64);
    return std::clamp(0.2f + bevel * (0.6f + 0.2f * rough), 0.0f, 1.0f);
}

} // namespace

const std::vector<std::string>& testHeightMapNames() {
    static const std::vector<std::string> names{"bumps", "step", "spikes", "bricks"};
    return names;
}

std::optional<TestHeightMap> testHeightMapFromName(const std::string& name) {
    const auto& names = testHeightMapNames();
    auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) return std::nullopt;
    return TestHeightMap(it - names.begin());
}

const char* testHeightMapName(TestHeightMap kind) {
    return testHeightMapNames()[size_t(kind)].c_str();
}

Image makeTestHeightMap(TestHeightMap kind, int size) {
    MESO_CHECK(size >= 8, "test height maps are at least 8 texels wide");
    Image image(size, size, 1);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            float u = (float(x) + 0.5f) / float(size), v = 1.0f - (float(y) + 0.5f) / float(size);
            float h = 0;
            switch (kind) {
            case TestHeightMap::kSmoothBumps: h = bumps(u, v); break;
            case TestHeightMap::kStep: h = step(x, size); break;
            case TestHeightMap::kSpikes: h = spikes(x, y, size); break;
            case TestHeightMap::kBricks: h = bricks(u, v); break;
            }
            image.at(x, y, 0) = h;
        }
    }
    return image;
}

} // namespace meso
