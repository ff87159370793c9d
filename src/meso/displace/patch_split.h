// Pre-split patches for tessellated ground truth: the base mesh cut into smaller triangles on
// the CPU so that per-texel tessellation of each piece stays within a small factor (GL allows
// 64 segments per edge, llvmpipe draws about 16). The split is linear: every attribute of a
// new vertex is the barycentric interpolation of its triangle's corners, so the tessellated
// surface is the one the whole triangle would have given with unlimited factors.
#pragma once

#include <meso/mesh/mesh.h>

#include <cstdint>

namespace meso {

// The length of the longest triangle edge of `mesh` (UV set 0) in texels of a width × height
// map. 0 for a mesh without UVs or triangles.
float longestEdgeTexels(const Mesh& mesh, int width, int height);

// Each triangle cut into n² triangles by the uniform barycentric grid (n ≥ 1; n = 1 returns a
// copy). Vertices on an original edge are shared by the triangles on both sides of it and
// computed from the edge's end points in one order (by position), so both sides get the same
// bits; corners keep their indices. Positions, normals (left unnormalized), every UV set and
// tangents (w: the sign of the interpolated w) are interpolated; winding is kept.
Mesh splitTriangles(const Mesh& mesh, int n);

// The vertex count splitTriangles(mesh, n) gives: V + E·(n − 1) + F·(n − 1)(n − 2) / 2, with E
// counted over distinct index pairs.
uint64_t splitVertexCount(const Mesh& mesh, int n);

} // namespace meso
