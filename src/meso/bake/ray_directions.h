// Which way the baker's rays go, and how far they reach. Three directions, per sample:
//
//   averaged  along the position-averaged normal (cage.h), i.e. from the cage point through the
//             low surface: one direction per point of the surface, shared by both sides of a
//             hard edge, so the rays of neighbouring faces leave no gap there. On a face that
//             ends in hard edges it leans toward them (at a 90° corner, (1,1,1)/√3): detail
//             that floats above the face lands shifted ("skew").
//   straight  against the low surface's own interpolated shading normal: no skew, but at a
//             convex hard edge the two faces' rays part and leave a wedge that no ray reaches.
//   auto      straight away from hard edges, averaged at them: the straightness s grows from
//             0 at a hard edge to 1 at the blend distance from it (smoothstep of the distance to
//             the nearest hard edge), and the direction is normalize((1-s)·averaged +
//             s·straight). The blend distance defaults to twice the larger reach, which keeps
//             the rays of the band from crossing (their lean changes by less than one unit of
//             reach per unit of distance).
//
// A skew mask (a greyscale image in the low mesh's UVs, 0 averaged, 1 straight, as Substance's
// skew correction and Marmoset's skew painting give) sets s texel by texel instead.
//
// Reach. A ray accepts hits from `front` outside to `back` inside the low surface, measured
// along the low surface's shading normal: a ray that leans by θ from it is front / cos θ long
// outside and back / cos θ inside, so every texel reaches the same depths. Heights are depths
// along the normal too. Without a front (back) distance, the reach is the depth of the cage
// point along the normal (an explicit cage: the ray starts at the cage, as xNormal's do).
//
// Hard edge: an edge of the low mesh whose two triangles give either end point different
// vertex normals (split normals); positions are matched bit for bit, as the cage matches them.
#pragma once

#include <meso/bake/low_surface.h>
#include <meso/bake/ray_scene.h>
#include <meso/bake/texel_sampler.h>
#include <meso/core/image.h>
#include <meso/mesh/mesh.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace meso {

enum class RayMode { kAuto, kAveraged, kStraight };

// "auto", "averaged", "straight".
const char* toString(RayMode mode);

struct RayDirectionOptions {
    RayMode mode = RayMode::kAuto;
    float blendMeshUnits = 0; // auto: the distance from a hard edge where rays are straight
    // A skew mask in UV set `uvSet` (channel 0: 0 averaged, 1 straight; sampled bilinearly,
    // repeating outside [0, 1]²); replaces `mode` where set. Not owned.
    const Image* skewMask = nullptr;
    int uvSet = 0;
};

// The straightness of every sample of a low mesh: per triangle either one value (no hard edge
// within the blend distance, a fixed mode) or the hard edges near it.
class RayDirections {
public:
    // Every sample averaged (the baker's default without RayDirections).
    RayDirections() = default;
    // `low` is the mesh the baker reads (normals, the UV set of the options).
    RayDirections(const Mesh& low, const RayDirectionOptions& options);

    // s in [0, 1] of a sample whose interpolated position is `position`.
    float straightness(const TexelSample& sample, const glm::vec3& position) const;
    // True (and s) if every sample of the triangle has the same straightness.
    bool uniform(uint32_t triangle, float& s) const {
        if (mUniform.empty()) return s = 0, true;
        s = mUniform[triangle];
        return s >= 0;
    }

    // How many hard edges the low mesh has (for reports and tests).
    size_t hardEdgeCount() const { return mHardEdgeCount; }

    // A hard edge from a to a + ab; inverseLength2 = 1 / |ab|² (0 for a point).
    struct Segment {
        glm::vec3 a, ab;
        float inverseLength2;
    };
    // The hard edges near triangle t, for lane-parallel straightness (empty with a mask or a
    // uniform triangle); the blend distance.
    std::span<const Segment> nearEdges(uint32_t t) const {
        if (mMask || mEdgeBegin.empty()) return {};
        return {mNearEdges.data() + mEdgeBegin[t], mEdgeBegin[t + 1] - mEdgeBegin[t]};
    }
    float blendMeshUnits() const { return mBlend; }
    bool usesMask() const { return mMask != nullptr; }

private:
    std::vector<float> mUniform;       // per triangle: s, or -1 when it varies
    std::vector<uint32_t> mEdgeBegin;  // per triangle + 1: its range of mNearEdges
    std::vector<Segment> mNearEdges;   // hard edges within the blend distance, per triangle
    std::vector<glm::vec2> mCornerUvs; // per corner (skew mask)
    const Image* mMask = nullptr;
    float mBlend = 0;
    size_t mHardEdgeCount = 0;
};

// The squared distance of (px, py, pz) to a segment, in a fixed order of operations (the packet
// loop computes the same bits lane by lane).
inline float segmentDistance2(float px, float py, float pz, const RayDirections::Segment& e) {
    const float qx = px - e.a.x, qy = py - e.a.y, qz = pz - e.a.z;
    const float along = (qx * e.ab.x + qy * e.ab.y + qz * e.ab.z) * e.inverseLength2;
    const float t = std::min(std::max(along, 0.0f), 1.0f);
    const float dx = qx - t * e.ab.x, dy = qy - t * e.ab.y, dz = qz - t * e.ab.z;
    return dx * dx + dy * dy + dz * dz;
}
// The straightness at squared distance `nearest2` from the nearest hard edge.
inline float edgeStraightness(float nearest2, float blend) {
    const float x = std::min(1.0f, std::sqrt(nearest2) / blend);
    return x * x * (3.0f - 2.0f * x);
}

// The smallest cos θ a ray's reach is divided by (rays at more than ~84° to the normal).
constexpr float kMinRayCosine = 0.1f;

// One lane of the ray set-up, on plain floats so that the packet loop vectorizes it: position
// p, cage point c and interpolated (unnormalized) normal n of the sample, straightness s.
// Writes the ray and returns false where it cannot be built this way (the cage touches the
// surface, or the normal vanishes): directedSampleRay handles those.
struct RayLane {
    float originX, originY, originZ, directionX, directionY, directionZ, tFar;
    float frontDepth, cosine;
};
inline bool rayLane(float px, float py, float pz, float cx, float cy, float cz, float nx, float ny,
                    float nz, float s, float maxFront, float maxBack, RayLane& out) {
    const float lx = px - cx, ly = py - cy, lz = pz - cz;
    const float cageDistance = std::sqrt(lx * lx + ly * ly + lz * lz);
    const float distance2 = cageDistance * cageDistance;
    const float position2 = px * px + py * py + pz * pz;
    const float normal2 = nx * nx + ny * ny + nz * nz;
    // The cage distance exceeds 1e-7 · max(1, |p|) (as two comparisons) and the normal is set.
    const bool ok = (distance2 > 1e-14f) & (distance2 > 1e-14f * position2) & (normal2 > 1e-30f);
    const float inverseL = 1.0f / cageDistance;
    const float ax = lx * inverseL, ay = ly * inverseL, az = lz * inverseL; // averaged, inward
    const float inverseN = 1.0f / std::sqrt(normal2);
    const float sx = -nx * inverseN, sy = -ny * inverseN, sz = -nz * inverseN; // straight
    const float bx = ax + s * (sx - ax), by = ay + s * (sy - ay), bz = az + s * (sz - az);
    const float inverseB = 1.0f / std::sqrt(bx * bx + by * by + bz * bz);
    const float dx = bx * inverseB, dy = by * inverseB, dz = bz * inverseB;
    const float cosA = std::max(ax * sx + ay * sy + az * sz, kMinRayCosine);
    const float cosD = std::max(dx * sx + dy * sy + dz * sz, kMinRayCosine);
    const float cageDepth = cageDistance * cosA;
    const float front = maxFront >= 0 ? maxFront : cageDepth;
    const float back = maxBack >= 0 ? maxBack : cageDepth;
    const float inverseC = 1.0f / cosD;
    const float tFront = front * inverseC;
    out.originX = px - tFront * dx, out.originY = py - tFront * dy, out.originZ = pz - tFront * dz;
    out.directionX = dx, out.directionY = dy, out.directionZ = dz;
    out.tFar = tFront + back * inverseC;
    out.frontDepth = front, out.cosine = cosD;
    return ok;
}

// The ray of one sample and its depth terms: the ray accepts t in [0, tFar]; a hit at t lies at
// height frontDepth - t·cosine along the normal (positive outside). `straightness` is s.
// maxFront / maxBack < 0: the cage point's depth. Bit-identical to setupPacketRays' lanes.
BakeRay directedSampleRay(const LowSurface& surface, const TexelSample& s, float straightness,
                          float maxFront, float maxBack, float& frontDepth, float& cosine);

} // namespace meso
