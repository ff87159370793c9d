// The rays of one 16-sample packet, set up lane-parallel: when every sample lies in one low
// triangle (the usual packet) its corners are broadcast and the interpolation, cage distance,
// direction and origin run as loops over the 16 lanes that the compiler turns into SIMD code.
// Every lane does exactly sampleRay's float operations in the same order, so the rays are
// bit-identical to it; lanes where the cage touches the low surface, and packets that span
// several low triangles, are built by sampleRay itself.
#pragma once

#include <meso/bake/low_surface.h>
#include <meso/bake/ray_scene.h>
#include <meso/bake/texel_sampler.h>

namespace meso {

// Writes the rays of samples [0, count) (count <= 16) into lanes [0, count) of `packet`
// (origin, direction, tNear, tFar) and each one's `front` distance into fronts[lane], as
// sampleRay(surface, samples[lane], maxFront, maxBack, fronts[lane]) does. Lanes [count, 16)
// repeat sample 0, so that Embree never reads uninitialized lanes; valid[lane] is -1 for the
// active lanes and 0 for the others.
void setupPacketRays(const LowSurface& surface, const TexelSample* samples, int count,
                     float maxFront, float maxBack, RayPacket16& packet, float* fronts,
                     int32_t* valid);

} // namespace meso
