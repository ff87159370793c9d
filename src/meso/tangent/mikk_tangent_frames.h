// meso's own implementation of the MikkTSpace tangent frames (Morten S. Mikkelsen, "Simulation
// of Wrinkled Surfaces Revisited", 2008, and the description in his reference implementation's
// header), built to give the reference's results corner for corner:
//
//  - input is per corner; corners are welded only where position, normal and UV compare equal
//    (float ==), so seams in any attribute split the frame;
//  - a quad is split along its shorter UV diagonal (ties: the shorter position diagonal, then
//    0–2), and its two triangles are forced to one UV orientation;
//  - triangles with two equal corner positions are excluded and take, per corner, the frame of
//    the first healthy corner with the same welded vertex (a corner without one keeps the
//    reference's default T = +X, w = -1); a quad with one such triangle copies frames inside
//    the quad;
//  - triangles with zero UV area or zero ∂P/∂s or ∂P/∂t join whichever group reaches them first
//    and add nothing to its average;
//  - around each welded vertex, triangles that share edges and have the same UV orientation
//    form a group; mirrored UVs therefore get their own group and w = -1;
//  - a group's tangent is the corner-angle weighted average of the triangles' ∂P/∂s projected
//    into the vertex's tangent plane, normalized (the reference's magnitudes: unit xyz, w = ±1).
//
// Work is split over welded vertices with parallelFor; results are identical at any thread
// count (each vertex is evaluated by one thread, in a fixed order).
#pragma once

#include <meso/tangent/tangent_space.h>

#include <glm/glm.hpp>

#include <vector>

namespace meso {

// The reference's output for every corner of `mesh` (same order as mesh.indices): xyz = unit
// tangent along ∂P/∂s, w = +1 for orientation-preserving UVs and -1 otherwise. The
// view must have UVs and unit normals, all finite (computeCornerTangents checks this). The
// tangent can be (0, 0, 0) where the reference's is (∂P/∂s parallel to N at every triangle of
// the group); computeCornerTangents replaces those.
std::vector<glm::vec4> mikkTSpaceTangents(const TangentMeshView& mesh);

} // namespace meso
