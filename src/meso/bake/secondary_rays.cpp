#include <meso/bake/secondary_rays.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace meso {

uint32_t hash32(uint32_t x) {
    x ^= x >> 16, x *= 0x7feb352du;
    x ^= x >> 15, x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

namespace {

float unitFloat(uint32_t bits) { return float(bits >> 8) * (1.0f / 16777216.0f); }

// The stratified cosine-weighted directions around `n`, kept on the side of `g` (the face
// normal turned towards n): calls visit(unit direction) for each of `count` rays.
template <class Visit>
void forCosineDirections(glm::vec3 n, glm::vec3 g, int count, uint32_t seed, Visit&& visit) {
    // Orthonormal basis around n (Duff et al., "Building an Orthonormal Basis, Revisited", 2017).
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z), b = n.x * n.y * a;
    const glm::vec3 t1(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
    const glm::vec3 t2(b, sign + n.y * n.y * a, -n.y);
    const int strata = std::max(1, int(std::sqrt(double(count))));
    for (int k = 0; k < count; ++k) {
        const uint32_t h = hash32(seed ^ hash32(uint32_t(k) * 0x9e3779b9u));
        // Stratified over a strata × strata grid where k falls in it, jittered by the hash.
        const int cell = k % (strata * strata);
        const float u1 = (float(cell % strata) + unitFloat(h)) / float(strata);
        const float u2 = (float(cell / strata) + unitFloat(hash32(h))) / float(strata);
        const float r = std::sqrt(u1), phi = 2.0f * std::numbers::pi_v<float> * u2;
        const float x = r * std::cos(phi), y = r * std::sin(phi);
        const float z = std::sqrt(std::max(0.0f, 1.0f - u1));
        glm::vec3 d = x * t1 + y * t2 + z * n;
        if (glm::dot(d, g) <= 0) d -= 2.0f * glm::dot(d, g) * g; // keep above the triangle
        visit(glm::normalize(d));
    }
}

// A hit's shading normal n, its face normal turned towards `side`·n, and the rays' origin.
struct RayBase {
    glm::vec3 n, g, origin;
};

RayBase rayBase(const RayScene& high, const BakeHit& hit, float offset, float side) {
    RayBase b;
    b.n = side * high.shadingNormal(hit);
    b.g = high.faceNormal(hit.triangle);
    if (glm::dot(b.g, b.n) < 0) b.g = -b.g;
    b.origin = high.hitPosition(hit) + offset * b.g;
    return b;
}

} // namespace

void occlusionRaysOf(const RayScene& high, const BakeHit& hit, const SecondaryRays& rays,
                     uint32_t seed, std::vector<BakeRay>& out) {
    const RayBase b = rayBase(high, hit, rays.offset, 1.0f);
    forCosineDirections(b.n, b.g, rays.count, seed, [&](glm::vec3 d) {
        out.push_back(BakeRay{b.origin, d, 0.0f, rays.distance});
    });
}

void thicknessRaysOf(const RayScene& high, const BakeHit& hit, const SecondaryRays& rays,
                     uint32_t seed, std::vector<BakeRay>& out) {
    const RayBase b = rayBase(high, hit, rays.offset, -1.0f);
    forCosineDirections(b.n, b.g, rays.count, seed, [&](glm::vec3 d) {
        out.push_back(
            BakeRay{b.origin, d, 0.0f, rays.distance / std::max(0.01f, glm::dot(d, b.n))});
    });
}

Occlusion castOcclusionRays(const RayScene& high, const BakeHit& hit, const SecondaryRays& rays,
                            uint32_t seed, bool wantBent) {
    const RayBase base = rayBase(high, hit, rays.offset, 1.0f);
    const glm::vec3 n = base.n, g = base.g, origin = base.origin;
    int open = 0;
    glm::vec3 occludedSum(0.0f);
    forCosineDirections(n, g, rays.count, seed, [&](glm::vec3 d) {
        const bool blocked = high.occluded(BakeRay{origin, d, 0.0f, rays.distance});
        open += !blocked;
        if (wantBent && blocked) occludedSum += d;
    });
    Occlusion result;
    result.open = rays.count > 0 ? float(open) / float(rays.count) : 1.0f;
    result.bent = n;
    if (wantBent && open > 0) {
        const glm::vec3 bent = (2.0f / 3.0f) * float(rays.count) * n - occludedSum;
        const float length = glm::length(bent);
        if (length > 0 && std::isfinite(length)) result.bent = bent / length;
    }
    return result;
}

float castThicknessRays(const RayScene& high, const BakeHit& hit, const SecondaryRays& rays,
                        uint32_t seed) {
    const RayBase base = rayBase(high, hit, rays.offset, -1.0f);
    const glm::vec3 inward = base.n, g = base.g, origin = base.origin;
    // Depths count from the hit itself, not from the offset origin.
    const float originDepth = rays.offset * glm::dot(g, inward);
    double depthSum = 0;
    forCosineDirections(inward, g, rays.count, seed, [&](glm::vec3 d) {
        // Far enough to see the whole distance along −n (cos θ ≥ 0.01 keeps tFar finite).
        const float cosine = glm::dot(d, inward);
        const BakeHit back = high.intersectEveryFace(
            BakeRay{origin, d, 0.0f, rays.distance / std::max(0.01f, cosine)});
        depthSum += back.hit ? std::clamp(originDepth + back.t * cosine, 0.0f, rays.distance)
                             : rays.distance;
    });
    return rays.count > 0 ? float(depthSum / double(rays.count)) : rays.distance;
}

} // namespace meso
