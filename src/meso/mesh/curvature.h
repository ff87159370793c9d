// Signed mean curvature of a triangle mesh per vertex, for the baker's curvature map.
//
// Method: the shape operator of each triangle from the change of the surface normal across it
// (Rusinkiewicz, "Estimating Curvatures and Their Derivatives on Triangle Meshes", 3DPVT 2004:
// the linear map S with S·e = Δn for the triangle's edges e, solved in the triangle's plane);
// only its trace is kept, H = tr(S) / 2. Normals are the surface's own, not the file's shading
// normals: area-weighted face normals summed over every vertex at the same position, so split
// (hard-edge) normals and UV seams do not change the shape. A vertex takes the area-weighted
// mean H of the triangles around its position. Sign: positive where the surface bends away
// from its normal (convex: a sphere of radius r with outward normals gives 1/r, a cylinder
// 1/(2r)), negative in concave places.
#pragma once

#include <meso/mesh/mesh.h>

#include <vector>

namespace meso {

// One value per vertex of `mesh`, in 1 / mesh units. Vertices of degenerate triangles only get 0.
std::vector<float> vertexMeanCurvature(const Mesh& mesh);

// The unit normal per vertex of the surface itself: area-weighted face normals summed over all
// vertices at the same position (zero where every adjacent triangle is degenerate).
std::vector<glm::vec3> positionWeldedNormals(const Mesh& mesh);

} // namespace meso
