// Shading of one traced packet for the tangent-space normal map, lane-parallel: the 16 hits'
// inputs (the high triangle's three vertex normals and barycentrics, the low triangle's corner
// normals, tangents, signs and per-vertex bitangents) are gathered into structure-of-arrays
// scratch, then the interpolation, cross products, Cramer solve and normalization run as plain
// loops over the 16 lanes that the compiler turns into SIMD code (SSE2 is enough). Every lane
// does exactly the float operations of RayScene::interpolatedNormal, LowSurface::frame and
// objectToTangentFast, in the same order, so results are bit-identical to the per-sample path;
// lanes that path would send to double precision (near-singular frames, a zero high normal)
// are masked and redone by it.
#pragma once

#include <meso/bake/low_surface.h>
#include <meso/bake/ray_scene.h>
#include <meso/bake/texel_sampler.h>
#include <meso/tangent/frame.h>

#include <glm/glm.hpp>

namespace meso {

// Writes the unit tangent-space normal of the hits of lanes [0, count) of a packet traced by
// RayScene::intersect16 into (x[lane], y[lane], z[lane]) (count <= 16; samples[lane] is the
// lane's texel sample), and 0 where a lane missed. Equals, bit for bit,
// objectToTangentFast(normal, surface.frame(samples[lane], mode), mode) with normal the high
// mesh's interpolated vertex normal at the hit (its shading normal where that is zero).
void shadeTangentNormals(const LowSurface& surface, const RayScene& high, const RayPacket16& packet,
                         const TexelSample* samples, int count, BitangentMode mode, float* x,
                         float* y, float* z);

} // namespace meso
