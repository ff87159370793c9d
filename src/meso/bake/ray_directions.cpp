// The ray directions of ray_directions.h. The nearest hard edge is found among the hard edges
// a uniform grid (cells at least the blend distance wide) files near each low triangle; the
// point-to-segment distance follows Ericson, "Real-Time Collision Detection", 2005, §5.1.2.
#include <meso/bake/ray_directions.h>

#include <meso/core/check.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <unordered_map>

namespace meso {

namespace {

using PositionKey = std::tuple<float, float, float>;
PositionKey keyOf(const glm::vec3& p) { return {p.x, p.y, p.z}; }

bool sameNormal(const glm::vec3& a, const glm::vec3& b) {
    const float la = glm::length(a), lb = glm::length(b);
    if (!(la > 0) || !(lb > 0)) return la == lb;
    return glm::dot(a, b) > 0.99995f * la * lb; // within about 0.6°
}

} // namespace

const char* toString(RayMode mode) {
    switch (mode) {
    case RayMode::kAuto: return "auto";
    case RayMode::kAveraged: return "averaged";
    case RayMode::kStraight: return "straight";
    }
    return "auto";
}

RayDirections::RayDirections(const Mesh& low, const RayDirectionOptions& options)
    : mMask(options.skewMask), mBlend(options.blendMeshUnits) {
    const size_t triangles = low.triangleCount();
    MESO_CHECK(low.hasNormals(), "ray directions need the low mesh's normals");
    if (mMask) {
        MESO_CHECK(options.uvSet >= 0 && options.uvSet < int(low.uvSets.size()),
                   "the skew mask needs the UV set");
        MESO_CHECK(!mMask->empty(), "the skew mask is empty");
        mUniform.assign(triangles, -1.0f);
        mCornerUvs.resize(low.indices.size());
        for (size_t c = 0; c < low.indices.size(); ++c)
            mCornerUvs[c] = low.uvSets[size_t(options.uvSet)][low.indices[c]];
        return;
    }
    if (options.mode != RayMode::kAuto || !(mBlend > 0)) {
        mUniform.assign(triangles, options.mode == RayMode::kAveraged ? 0.0f : 1.0f);
        return;
    }

    // Hard edges: per undirected edge (its end points' bits), the first triangle's normals at
    // both ends; a later triangle with other normals there makes it hard.
    struct EdgeRecord {
        glm::vec3 normalAtA, normalAtB;
        bool hard = false;
        glm::vec3 a, b;
    };
    std::map<std::pair<PositionKey, PositionKey>, EdgeRecord> edges;
    for (size_t t = 0; t < triangles; ++t)
        for (int e = 0; e < 3; ++e) {
            uint32_t ia = low.indices[3 * t + size_t(e)];
            uint32_t ib = low.indices[3 * t + size_t((e + 1) % 3)];
            PositionKey ka = keyOf(low.positions[ia]), kb = keyOf(low.positions[ib]);
            if (kb < ka) std::swap(ka, kb), std::swap(ia, ib);
            if (ka == kb) continue; // a degenerate edge
            const auto [it, inserted] =
                edges.try_emplace({ka, kb}, EdgeRecord{low.normals[ia], low.normals[ib], false,
                                                       low.positions[ia], low.positions[ib]});
            if (!inserted && (!sameNormal(it->second.normalAtA, low.normals[ia]) ||
                              !sameNormal(it->second.normalAtB, low.normals[ib])))
                it->second.hard = true;
        }
    struct Edge {
        glm::vec3 a, b;
    };
    std::vector<Edge> hard;
    for (const auto& [key, record] : edges)
        if (record.hard) hard.push_back({record.a, record.b});
    mHardEdgeCount = hard.size();
    mUniform.assign(triangles, 1.0f);
    mEdgeBegin.assign(triangles + 1, 0);
    if (hard.empty()) return;

    // A grid of the hard edges, each filed in every cell its bounds (grown by the blend
    // distance) reach.
    const Bounds bounds = computeBounds(low);
    const float cell = std::max(mBlend, glm::length(bounds.extent()) / 256.0f);
    const auto cellOf = [&](const glm::vec3& p) {
        return glm::ivec3(glm::floor((p - bounds.min) / cell));
    };
    const auto cellKey = [](const glm::ivec3& c) {
        return (uint64_t(uint32_t(c.x + (1 << 20))) << 42) ^
               (uint64_t(uint32_t(c.y + (1 << 20))) << 21) ^ uint64_t(uint32_t(c.z + (1 << 20)));
    };
    std::unordered_map<uint64_t, std::vector<uint32_t>> grid;
    bool everyEdge = false; // an edge too long to file: every triangle looks at every edge
    for (uint32_t h = 0; h < uint32_t(hard.size()); ++h) {
        const glm::ivec3 lo = cellOf(glm::min(hard[h].a, hard[h].b) - mBlend);
        const glm::ivec3 hi = cellOf(glm::max(hard[h].a, hard[h].b) + mBlend);
        const double cells =
            double(hi.x - lo.x + 1) * double(hi.y - lo.y + 1) * double(hi.z - lo.z + 1);
        if (cells > 1e6) {
            everyEdge = true;
            break;
        }
        for (int z = lo.z; z <= hi.z; ++z)
            for (int y = lo.y; y <= hi.y; ++y)
                for (int x = lo.x; x <= hi.x; ++x) grid[cellKey({x, y, z})].push_back(h);
    }
    std::vector<uint32_t> near;
    for (size_t t = 0; t < triangles; ++t) {
        glm::vec3 p[3];
        for (int k = 0; k < 3; ++k) p[k] = low.positions[low.indices[3 * t + size_t(k)]];
        const glm::vec3 tlo = glm::min(p[0], glm::min(p[1], p[2]));
        const glm::vec3 thi = glm::max(p[0], glm::max(p[1], p[2]));
        const glm::ivec3 lo = cellOf(tlo), hi = cellOf(thi);
        const double cells =
            double(hi.x - lo.x + 1) * double(hi.y - lo.y + 1) * double(hi.z - lo.z + 1);
        near.clear();
        if (everyEdge || cells > double(hard.size()) || cells > 1e6)
            for (uint32_t h = 0; h < uint32_t(hard.size()); ++h) near.push_back(h);
        else
            for (int z = lo.z; z <= hi.z; ++z)
                for (int y = lo.y; y <= hi.y; ++y)
                    for (int x = lo.x; x <= hi.x; ++x)
                        if (const auto it = grid.find(cellKey({x, y, z})); it != grid.end())
                            near.insert(near.end(), it->second.begin(), it->second.end());
        std::sort(near.begin(), near.end());
        near.erase(std::unique(near.begin(), near.end()), near.end());
        const size_t before = mNearEdges.size();
        for (uint32_t h : near) {
            // Keep the edges whose bounds come within the blend distance of the triangle's.
            const glm::vec3 elo = glm::min(hard[h].a, hard[h].b) - mBlend;
            const glm::vec3 ehi = glm::max(hard[h].a, hard[h].b) + mBlend;
            if (glm::any(glm::lessThan(ehi, tlo)) || glm::any(glm::greaterThan(elo, thi))) continue;
            const glm::vec3 ab = hard[h].b - hard[h].a;
            const float length2 = glm::dot(ab, ab);
            mNearEdges.push_back({hard[h].a, ab, length2 > 0 ? 1.0f / length2 : 0.0f});
        }
        if (mNearEdges.size() > before) mUniform[t] = -1.0f;
        mEdgeBegin[t + 1] = uint32_t(mNearEdges.size());
    }
}

float RayDirections::straightness(const TexelSample& sample, const glm::vec3& position) const {
    float s;
    if (uniform(sample.triangle, s)) return s;
    if (mMask) {
        const glm::vec2* uv = &mCornerUvs[3 * size_t(sample.triangle)];
        const glm::vec3& w = sample.barycentric;
        glm::vec2 at = w.x * uv[0] + w.y * uv[1] + w.z * uv[2];
        at -= glm::floor(at);
        // Texel centres at (x + 0.5) / W; v up, rows down.
        const float x = at.x * float(mMask->width()) - 0.5f;
        const float y = (1.0f - at.y) * float(mMask->height()) - 0.5f;
        const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
        const float fx = x - float(x0), fy = y - float(y0);
        const auto texel = [&](int tx, int ty) {
            tx = std::clamp(tx, 0, mMask->width() - 1), ty = std::clamp(ty, 0, mMask->height() - 1);
            return mMask->at(tx, ty, 0);
        };
        const float v = (1 - fy) * ((1 - fx) * texel(x0, y0) + fx * texel(x0 + 1, y0)) +
                        fy * ((1 - fx) * texel(x0, y0 + 1) + fx * texel(x0 + 1, y0 + 1));
        return std::clamp(v, 0.0f, 1.0f);
    }
    float nearest2 = mBlend * mBlend;
    for (const Segment& e : nearEdges(sample.triangle))
        nearest2 = std::min(nearest2, segmentDistance2(position.x, position.y, position.z, e));
    return edgeStraightness(nearest2, mBlend);
}

BakeRay directedSampleRay(const LowSurface& surface, const TexelSample& s, float straightness,
                          float maxFront, float maxBack, float& frontDepth, float& cosine) {
    const LowTriangle& t = surface.triangle(s.triangle);
    const glm::vec3 p = interpolateCorners(t.position, s.barycentric);
    const glm::vec3 c = interpolateCorners(t.cage, s.barycentric);
    const glm::vec3 n = interpolateCorners(t.normal, s.barycentric);
    RayLane lane;
    BakeRay ray;
    if (rayLane(p.x, p.y, p.z, c.x, c.y, c.z, n.x, n.y, n.z, straightness, maxFront, maxBack,
                lane)) {
        ray.origin = glm::vec3(lane.originX, lane.originY, lane.originZ);
        ray.direction = glm::vec3(lane.directionX, lane.directionY, lane.directionZ);
        ray.tFar = lane.tFar;
        frontDepth = lane.frontDepth, cosine = lane.cosine;
        return ray;
    }
    // The cage touches the surface (or the normal vanishes): averaged is minus the interpolated
    // position-averaged normal, straight minus the shading normal (else the averaged one).
    const glm::vec3 smooth = interpolateCorners(t.smoothNormal, s.barycentric);
    const float smoothLength = glm::length(smooth);
    const glm::vec3 averaged = smoothLength > 0 ? -smooth / smoothLength : glm::vec3(0, 0, -1);
    const float normalLength = glm::length(n);
    const glm::vec3 straight = normalLength > 0 ? -n / normalLength : averaged;
    glm::vec3 d = averaged + straightness * (straight - averaged);
    const float dLength = glm::length(d);
    d = dLength > 0 ? d / dLength : straight;
    const float cageDepth =
        glm::length(p - c) * std::max(glm::dot(averaged, straight), kMinRayCosine);
    cosine = std::max(glm::dot(d, straight), kMinRayCosine);
    frontDepth = maxFront >= 0 ? maxFront : cageDepth;
    const float back = maxBack >= 0 ? maxBack : cageDepth;
    const float tFront = frontDepth / cosine;
    ray.origin = p - tFront * d;
    ray.direction = d;
    ray.tNear = 0;
    ray.tFar = tFront + back / cosine;
    return ray;
}

} // namespace meso
