#include <meso/bake/packet_rays.h>

#include <meso/core/simd_clones.h>

#include <algorithm>
#include <cmath>

namespace meso {

namespace {

constexpr int kLanes = RayPacket16::kSize;

void putRay(RayPacket16& packet, int lane, const BakeRay& ray) {
    packet.originX[lane] = ray.origin.x, packet.originY[lane] = ray.origin.y;
    packet.originZ[lane] = ray.origin.z;
    packet.directionX[lane] = ray.direction.x, packet.directionY[lane] = ray.direction.y;
    packet.directionZ[lane] = ray.direction.z;
    packet.tNear[lane] = ray.tNear, packet.tFar[lane] = ray.tFar;
}

} // namespace

MESO_SIMD_CLONES void setupPacketRays(const LowSurface& surface, const TexelSample* samples,
                                      int count, float maxFront, float maxBack, RayPacket16& packet,
                                      float* fronts, int32_t* valid) {
    for (int i = 0; i < kLanes; ++i) valid[i] = i < count ? -1 : 0;
    // Corner positions and cage points per lane: broadcast when every lane is inside one low
    // triangle (the usual packet), gathered lane by lane otherwise.
    alignas(64) float w[3][kLanes];
    alignas(64) float p[3][3][kLanes], c[3][3][kLanes]; // [corner][axis][lane]
    bool shared = true;
    for (int i = 0; i < kLanes; ++i) {
        const TexelSample& s = samples[i < count ? i : 0];
        w[0][i] = s.barycentric.x, w[1][i] = s.barycentric.y, w[2][i] = s.barycentric.z;
        shared &= s.triangle == samples[0].triangle;
    }
    auto put = [&](int lane, const LowTriangle& t) {
        for (int k = 0; k < 3; ++k)
            for (int axis = 0; axis < 3; ++axis)
                p[k][axis][lane] = t.position[k][axis], c[k][axis][lane] = t.cage[k][axis];
    };
    if (shared) {
        const LowTriangle& t = surface.triangle(samples[0].triangle);
        for (int i = 0; i < kLanes; ++i) put(i, t);
    } else
        for (int i = 0; i < kLanes; ++i)
            put(i, surface.triangle(samples[i < count ? i : 0].triangle));

    alignas(64) int32_t fast[kLanes];
    alignas(64) float front[kLanes];
    for (int i = 0; i < kLanes; ++i) {
        const float px = w[0][i] * p[0][0][i] + w[1][i] * p[1][0][i] + w[2][i] * p[2][0][i];
        const float py = w[0][i] * p[0][1][i] + w[1][i] * p[1][1][i] + w[2][i] * p[2][1][i];
        const float pz = w[0][i] * p[0][2][i] + w[1][i] * p[1][2][i] + w[2][i] * p[2][2][i];
        const float cx = w[0][i] * c[0][0][i] + w[1][i] * c[1][0][i] + w[2][i] * c[2][0][i];
        const float cy = w[0][i] * c[0][1][i] + w[1][i] * c[1][1][i] + w[2][i] * c[2][1][i];
        const float cz = w[0][i] * c[0][2][i] + w[1][i] * c[1][2][i] + w[2][i] * c[2][2][i];
        const float lx = px - cx, ly = py - cy, lz = pz - cz;
        const float cageDistance = std::sqrt(lx * lx + ly * ly + lz * lz);
        const float position2 = px * px + py * py + pz * pz;
        // sampleRay's test cd² > 1e-14 · max(1, |p|²), as two comparisons (rounding is monotone,
        // so the product of the max is the max of the products).
        const float distance2 = cageDistance * cageDistance;
        fast[i] = (distance2 > 1e-14f) & (distance2 > 1e-14f * position2) ? -1 : 0;
        const float inverse = 1.0f / cageDistance;
        const float dx = lx * inverse, dy = ly * inverse, dz = lz * inverse;
        front[i] = maxFront >= 0 ? maxFront : cageDistance;
        const float back = maxBack >= 0 ? maxBack : cageDistance;
        packet.originX[i] = px - front[i] * dx;
        packet.originY[i] = py - front[i] * dy;
        packet.originZ[i] = pz - front[i] * dz;
        packet.directionX[i] = dx, packet.directionY[i] = dy, packet.directionZ[i] = dz;
        packet.tNear[i] = 0.0f;
        packet.tFar[i] = front[i] + back;
    }
    for (int i = 0; i < count; ++i) fronts[i] = front[i];
    // Where the cage touches the low surface the ray goes against the averaged normal.
    for (int i = 0; i < kLanes; ++i)
        if (!fast[i]) {
            float f;
            putRay(packet, i, sampleRay(surface, samples[i < count ? i : 0], maxFront, maxBack, f));
            if (i < count) fronts[i] = f;
        }
}

} // namespace meso
