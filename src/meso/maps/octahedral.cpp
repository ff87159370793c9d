// Octahedral encoding after Cigolle et al. 2014 (JCGT 3(2)), §3.3 and §4.
#include <meso/maps/octahedral.h>

#include <cmath>

namespace meso {

namespace {

float signNotZero(float v) { return v >= 0.0f ? 1.0f : -1.0f; }

int octMaxCode(int bits) { return (1 << (bits - 1)) - 1; }

} // namespace

glm::vec2 octProject(const glm::vec3& n) {
    const float l1 = std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
    if (!(l1 > 0.0f)) return {0.0f, 0.0f};
    glm::vec2 p(n.x / l1, n.y / l1);
    // Fold the lower hemisphere over the diagonals (§3.3).
    if (n.z < 0.0f)
        p = glm::vec2((1.0f - std::abs(p.y)) * signNotZero(p.x),
                      (1.0f - std::abs(p.x)) * signNotZero(p.y));
    return p;
}

glm::vec3 octUnproject(glm::vec2 p) {
    p = glm::clamp(p, glm::vec2(-1.0f), glm::vec2(1.0f));
    glm::vec3 n(p.x, p.y, 1.0f - std::abs(p.x) - std::abs(p.y));
    if (n.z < 0.0f) {
        const float x = n.x;
        n.x = (1.0f - std::abs(n.y)) * signNotZero(x);
        n.y = (1.0f - std::abs(x)) * signNotZero(n.y);
    }
    return glm::normalize(n);
}

glm::ivec2 octQuantize(glm::vec2 p, int bits) {
    const int m = octMaxCode(bits);
    p = glm::clamp(p, glm::vec2(-1.0f), glm::vec2(1.0f));
    return {int(std::lround(p.x * float(m))) + m, int(std::lround(p.y * float(m))) + m};
}

glm::vec2 octDequantize(glm::ivec2 code, int bits) {
    const float m = float(octMaxCode(bits));
    const glm::vec2 p((float(code.x) - m) / m, (float(code.y) - m) / m);
    return glm::clamp(p, glm::vec2(-1.0f), glm::vec2(1.0f));
}

glm::ivec2 octEncodeNearest(const glm::vec3& n, int bits) {
    return octQuantize(octProject(n), bits);
}

glm::vec3 octDecode(glm::ivec2 code, int bits) { return octUnproject(octDequantize(code, bits)); }

glm::ivec2 octEncodePrecise(const glm::vec3& n, int bits) {
    const int m = octMaxCode(bits);
    const glm::vec2 p = glm::clamp(octProject(n), glm::vec2(-1.0f), glm::vec2(1.0f));
    const glm::vec2 scaled = p * float(m) + float(m);
    const glm::ivec2 base(int(std::floor(scaled.x)), int(std::floor(scaled.y)));
    const glm::vec3 target = glm::normalize(n);
    // Compare squared distances, not dot products: for 16-bit codes the angles are ~1e-5 rad,
    // below the resolution of a float cosine near 1.
    const auto distance2 = [&](glm::ivec2 code) {
        const glm::vec3 d = octDecode(code, bits) - target;
        return glm::dot(d, d);
    };
    glm::ivec2 best = octQuantize(p, bits);
    float bestDistance = distance2(best);
    // §4: the best of the four codes around the point (floor/ceil of each coordinate).
    for (int dy = 0; dy <= 1; ++dy)
        for (int dx = 0; dx <= 1; ++dx) {
            const glm::ivec2 code = glm::clamp(base + glm::ivec2(dx, dy), 0, 2 * m);
            const float d = distance2(code);
            if (d < bestDistance) bestDistance = d, best = code;
        }
    return best;
}

} // namespace meso
