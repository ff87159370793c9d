#include <meso/displace/height_march.h>

#include <meso/core/check.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace meso {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

LayerHit hitAt(const LayerRay& ray, float depth, int fetches) {
    return LayerHit{ray.at(depth), depth, fetches};
}

// The steep search shared by steep, pom and relief: stops at the first layer at or below the
// surface. Returns the last two (depth, surface depth) pairs.
struct LinearSearch {
    float depthBefore = 0, surfaceBefore = 0; // the last sample above the surface
    float depthAfter = 0, surfaceAfter = 0;   // the first at or below it
    int fetches = 0;
};

LinearSearch linearSearch(const HeightField& field, const LayerRay& ray, int steps) {
    MESO_CHECK(steps >= 1, "a linear search needs at least one step");
    const float layer = 1.0f / float(steps);
    LinearSearch s;
    float depth = 0.0f;
    float surface = field.depth(ray.at(depth));
    s.fetches = 1;
    s.depthBefore = depth;
    s.surfaceBefore = surface;
    for (int i = 1; i <= steps && depth < surface; ++i) {
        s.depthBefore = depth;
        s.surfaceBefore = surface;
        depth = i == steps ? 1.0f : float(i) * layer;
        surface = field.depth(ray.at(depth));
        ++s.fetches;
    }
    s.depthAfter = depth;
    s.surfaceAfter = surface;
    return s;
}

// Position of x in a node [lo, lo + size) of a wrapped or clamped axis: the node's extent in
// unwrapped cell coordinates. Returns false where a clamped axis leaves the image (the march
// then works at level 0, whose cells there use clamped heights exactly).
bool nodeExtent(int cell, int level, int size, HeightWrap wrap, int& lo, int& hi) {
    int tile = 0, local = cell;
    if (wrap == HeightWrap::kRepeat) {
        tile = cell >= 0 ? cell / size : -((-cell + size - 1) / size);
        local = cell - tile * size;
    } else if (cell < 0 || cell >= size) {
        if (level > 0) return false;
        lo = cell;
        hi = cell + 1;
        return true;
    }
    int node = local >> level;
    lo = tile * size + (node << level);
    hi = std::min(lo + (1 << level), tile * size + size);
    return true;
}

float exitDepth(float position, float slope, int lo, int hi, float depth) {
    if (slope > 0) return depth + (float(hi) - position) / slope;
    if (slope < 0) return depth + (float(lo) - position) / slope;
    return kInfinity;
}

int cellIndex(float cellCoordinate, float slope) {
    // Break ties on a cell boundary towards where the ray goes.
    const float nudge = 1e-4f;
    return int(std::floor(cellCoordinate + (slope > 0 ? nudge : slope < 0 ? -nudge : 0.0f)));
}

} // namespace

int adaptiveStepCount(float cosTheta, int minSteps, int maxSteps) {
    MESO_CHECK(minSteps >= 1 && minSteps <= maxSteps, "need 1 <= minSteps <= maxSteps");
    float c = std::clamp(std::abs(cosTheta), 0.0f, 1.0f);
    return int(std::lround(float(maxSteps) + (float(minSteps) - float(maxSteps)) * c));
}

LayerHit marchParallax(const HeightField& field, const LayerRay& ray) {
    float depth = field.depth(ray.entryTexels);
    // Offset limiting: the sideways offset is slope · depth · cos θ = depth · tan θ · cos θ,
    // i.e. at most the layer depth, instead of slope · depth, which grows without bound.
    float limited = depth * ray.cosTheta;
    return LayerHit{ray.entryTexels + limited * ray.slopeTexelsPerDepth, depth, 1};
}

LayerHit marchSteep(const HeightField& field, const LayerRay& ray, int steps) {
    LinearSearch s = linearSearch(field, ray, steps);
    return hitAt(ray, s.depthAfter, s.fetches);
}

LayerHit marchPom(const HeightField& field, const LayerRay& ray, int steps) {
    LinearSearch s = linearSearch(field, ray, steps);
    if (s.depthAfter == s.depthBefore) return hitAt(ray, s.depthAfter, s.fetches);
    // Zero of f(d) = surface(d) - d on the line through the two samples (Tatarchuk 2006).
    float before = s.surfaceBefore - s.depthBefore; // > 0: above the surface
    float after = s.surfaceAfter - s.depthAfter;    // <= 0: at or below it
    float weight = after / (after - before);        // weight of the sample before
    float depth = s.depthBefore * weight + s.depthAfter * (1.0f - weight);
    return hitAt(ray, depth, s.fetches);
}

LayerHit marchRelief(const HeightField& field, const LayerRay& ray, int steps, int binarySteps) {
    LinearSearch s = linearSearch(field, ray, steps);
    float above = s.depthBefore, below = s.depthAfter;
    int fetches = s.fetches;
    if (above == below) return hitAt(ray, below, fetches);
    for (int i = 0; i < binarySteps; ++i) {
        float middle = 0.5f * (above + below);
        ++fetches;
        if (middle >= field.depth(ray.at(middle)))
            below = middle;
        else
            above = middle;
    }
    return hitAt(ray, 0.5f * (above + below), fetches);
}

float intersectCell(const HeightField& field, const LayerRay& ray, int i, int j, float depthBegin,
                    float depthEnd) {
    // Patch: h(fx, fy) = A + B fx + C fy + E fx fy over fx, fy in [0, 1] (Eq. of bilinear
    // interpolation). Along the ray fx = a + sx d, fy = b + sy d, and the ray is at or below the
    // surface where g(d) = d - 1 + h(d) >= 0, with g quadratic: q2 d² + q1 d + q0.
    const double h00 = field.texel(i, j), h10 = field.texel(i + 1, j);
    const double h01 = field.texel(i, j + 1), h11 = field.texel(i + 1, j + 1);
    const double A = h00, B = h10 - h00, C = h01 - h00, E = h11 - h10 - h01 + h00;
    const double a = double(ray.entryTexels.x) - (double(i) + 0.5);
    const double b = double(ray.entryTexels.y) - (double(j) + 0.5);
    const double sx = ray.slopeTexelsPerDepth.x, sy = ray.slopeTexelsPerDepth.y;
    const double q2 = E * sx * sy;
    const double q1 = 1.0 + B * sx + C * sy + E * (a * sy + b * sx);
    const double q0 = -1.0 + A + B * a + C * b + E * a * b;
    auto g = [&](double d) { return (q2 * d + q1) * d + q0; };
    const double d0 = depthBegin, d1 = depthEnd;
    if (g(d0) >= 0) return float(d0);
    // g(d0) < 0: the first root in (d0, d1].
    double best = -1.0;
    auto consider = [&](double root) {
        if (root > d0 && root <= d1 + 1e-9 && (best < 0 || root < best)) best = root;
    };
    if (std::abs(q2) < 1e-12) {
        if (q1 != 0) consider(-q0 / q1);
    } else {
        double disc = q1 * q1 - 4 * q2 * q0;
        if (disc >= 0) {
            // Numerically stable roots (no cancellation).
            double q = -0.5 * (q1 + std::copysign(std::sqrt(disc), q1));
            if (q != 0) consider(q0 / q);
            consider(q / q2);
        }
    }
    if (best < 0) return -1.0f;
    return float(std::min(best, d1));
}

LayerHit traceExact(const HeightField& field, const LayerRay& ray) {
    // 2D DDA over cells in cell coordinates c = texel - 0.5, where cell (i, j) spans [i, i+1].
    const glm::vec2 s = ray.slopeTexelsPerDepth;
    float depth = 0.0f;
    int fetches = 0;
    for (int guard = 0; guard < 1 << 20 && depth < 1.0f; ++guard) {
        glm::vec2 c = ray.at(depth) - 0.5f;
        int i = cellIndex(c.x, s.x), j = cellIndex(c.y, s.y);
        float exit = std::min(
            {exitDepth(c.x, s.x, i, i + 1, depth), exitDepth(c.y, s.y, j, j + 1, depth), 1.0f});
        ++fetches;
        float hit = intersectCell(field, ray, i, j, depth, exit);
        if (hit >= 0) return hitAt(ray, hit, fetches);
        depth = std::max(exit, depth);
        if (exit >= 1.0f) break;
    }
    return hitAt(ray, 1.0f, fetches);
}

LayerHit marchMaxMip(const HeightField& field, const MaxMipmap& mips, const LayerRay& ray,
                     int maxIterations) {
    MESO_CHECK(mips.levelCount() > 0 && mips.levels[0].width() == field.width() &&
                   mips.levels[0].height() == field.height(),
               "the max mipmap must be built from this height field");
    const glm::vec2 s = ray.slopeTexelsPerDepth;
    const int top = mips.levelCount() - 1;
    const int w = field.width(), h = field.height();
    // Start at the level whose nodes span the ray's whole sideways travel through the layer.
    // Any start level is exact (every node test is conservative); this one spares a frontal ray
    // the descent from the root.
    const float travel = std::max(std::abs(s.x), std::abs(s.y));
    int level = std::min(top, int(std::ceil(std::log2(0.25f * travel + 1.0f))));
    float depth = 0.0f;
    int fetches = 0;
    for (int iteration = 0; iteration < maxIterations && depth < 1.0f; ++iteration) {
        glm::vec2 c = ray.at(depth) - 0.5f;
        int ci = cellIndex(c.x, s.x), cj = cellIndex(c.y, s.y);
        int x0, x1, y0, y1;
        bool inside = nodeExtent(ci, level, w, field.wrap, x0, x1) &&
                      nodeExtent(cj, level, h, field.wrap, y0, y1);
        if (!inside) {
            level = 0;
            nodeExtent(ci, 0, w, field.wrap, x0, x1);
            nodeExtent(cj, 0, h, field.wrap, y0, y1);
        }
        float exit = std::min(
            {exitDepth(c.x, s.x, x0, x1, depth), exitDepth(c.y, s.y, y0, y1, depth), 1.0f});
        ++fetches;
        if (level == 0) {
            // One textureGather of the cell's corners gives both its maximum and its patch.
            float nodeTop = 1.0f - std::max({field.texel(ci, cj), field.texel(ci + 1, cj),
                                             field.texel(ci, cj + 1), field.texel(ci + 1, cj + 1)});
            if (nodeTop < exit) {
                float hit = intersectCell(field, ray, ci, cj, std::max(depth, nodeTop), exit);
                if (hit >= 0) return hitAt(ray, hit, fetches);
            }
        } else {
            const Image& m = mips.levels[size_t(level)];
            int li = (((ci % w) + w) % w) >> level, lj = (((cj % h) + h) % h) >> level;
            float nodeTop = 1.0f - m.at(li, lj, 0); // the shallowest depth reached in the node
            if (nodeTop < exit) {
                // Two levels down at once: most rays that reach below a node's maximum also
                // reach below its child's (measured: 0.31 instead of 0.34 of pom@64's fetches in
                // bench_inverse_displacement), and every node test stays conservative, so the
                // march stays exact.
                depth = std::max(depth, nodeTop);
                level = std::max(0, level - 2);
                continue;
            }
        }
        // The ray passes the node without a hit: go on to its neighbour, one level up if the
        // step left the parent node (inside the parent, the parent's test would only descend).
        float next = std::max(exit, depth);
        if (level < top) {
            glm::vec2 cn = ray.at(next) - 0.5f;
            int ni = cellIndex(cn.x, s.x), nj = cellIndex(cn.y, s.y);
            int px0, px1, py0, py1;
            if (nodeExtent(ci, level + 1, w, field.wrap, px0, px1) &&
                nodeExtent(cj, level + 1, h, field.wrap, py0, py1) &&
                (ni < px0 || ni >= px1 || nj < py0 || nj >= py1))
                ++level;
        }
        depth = next;
    }
    return hitAt(ray, std::min(depth, 1.0f), fetches);
}

float lightVisibilityHard(const HeightField& field, glm::vec2 point, float depth,
                          glm::vec2 towardLightSlope, int steps, int* fetches) {
    MESO_CHECK(steps >= 1, "a shadow march needs at least one step");
    int count = 0;
    float visibility = 1.0f;
    for (int i = 1; i <= steps; ++i) {
        float rise = depth * float(i) / float(steps); // how far the ray has climbed
        float rayDepth = depth - rise;
        ++count;
        // A small bias keeps the surface from shadowing itself where the ray leaves it.
        if (field.depth(point + rise * towardLightSlope) < rayDepth - 1e-3f) {
            visibility = 0.0f;
            break;
        }
    }
    if (fetches) *fetches += count;
    return visibility;
}

float lightVisibilitySoft(const HeightField& field, glm::vec2 point, float depth,
                          glm::vec2 towardLightSlope, int steps, float softness, int* fetches) {
    MESO_CHECK(steps >= 1, "a shadow march needs at least one step");
    const float h0 = 1.0f - depth;
    float shadow = 0.0f;
    for (int i = 0; i < steps; ++i) {
        float rise = depth * float(i + 1) / float(steps);
        float hi = field.sample(point + rise * towardLightSlope);
        shadow = std::max(shadow, (hi - h0) / float(i + 1) * softness);
    }
    if (fetches) *fetches += steps;
    return 1.0f - std::clamp(shadow, 0.0f, 1.0f);
}

} // namespace meso
