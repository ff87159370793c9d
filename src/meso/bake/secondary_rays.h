// The baker's secondary rays, cast from a primary ray's hit on the high mesh: occlusion (the
// ao map and bent normals share them) and thickness. Directions are cosine-weighted around the
// shading normal (Malley's method: uniform disk points projected up; Pharr, Jakob, Humphreys,
// "Physically Based Rendering", 4th ed., §A.5.3), stratified over a √n × √n grid and jittered
// by a hash of the texel and sample, so results do not depend on the thread count.
#pragma once

#include <meso/bake/ray_scene.h>

#include <cstdint>
#include <vector>

namespace meso {

struct SecondaryRays {
    int count = 16;     // rays per hit
    float distance = 1; // mesh units: occluders (or back faces) farther than this do not count
    float offset = 0;   // rays leave the hit this far along its face normal (past rounding)
};

struct Occlusion {
    float open = 1;          // share of the rays that escape within the distance (the ao map)
    glm::vec3 bent{0, 0, 1}; // unit mean open direction (object space; the normal when all close)
};

// Occlusion rays over the hemisphere of the shading normal n. A direction below the hit's
// triangle is mirrored above it. The bent normal uses the known mean of every cosine-weighted
// direction, (2/3)·n, as a control variate: bent ∝ (2/3)·count·n − Σ occluded directions, which
// has the expectation of Σ open directions but no noise where nothing occludes (an open plane
// gives n exactly). `wantBent` false skips that sum.
Occlusion castOcclusionRays(const RayScene& high, const BakeHit& hit, const SecondaryRays& rays,
                            uint32_t seed, bool wantBent);

// Mean depth, along the inward normal −n, of the high surface met by rays cast inward over the
// hemisphere of −n from the hit: each ray contributes t·cos θ (θ its angle to −n), or the
// distance when it meets nothing that deep. So a slab of width w gives w for every ray, and a
// sphere of radius R gives R (E[2R cos² θ] under cosine weighting). Rays see every triangle,
// also with ignoreBackfaces. In mesh units, in [0, distance].
float castThicknessRays(const RayScene& high, const BakeHit& hit, const SecondaryRays& rays,
                        uint32_t seed);

// The rays castOcclusionRays and castThicknessRays cast from a hit, in their order, appended
// to `out` (for the benchmark's bare Embree loop, which casts the same rays).
void occlusionRaysOf(const RayScene& high, const BakeHit& hit, const SecondaryRays& rays,
                     uint32_t seed, std::vector<BakeRay>& out);
void thicknessRaysOf(const RayScene& high, const BakeHit& hit, const SecondaryRays& rays,
                     uint32_t seed, std::vector<BakeRay>& out);

uint32_t hash32(uint32_t x);

} // namespace meso
