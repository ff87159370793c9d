// The cage the baker's rays start from: per corner of the low mesh, a point outside (or on) the
// low surface. Either an explicit cage mesh with the low mesh's topology (moved vertices), or
// the low surface pushed out along averaged normals: normals averaged over every vertex at the
// same position, so a hard edge (split normals) still gets one direction and the cage stays
// closed there, and rays on both sides of the edge leave the same points.
#pragma once

#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace meso {

struct CageCorners {
    std::vector<glm::vec3> positions;     // one per corner of the low mesh (3 per triangle)
    std::vector<glm::vec3> smoothNormals; // unit, one per corner: position-averaged normals
};

// Area-weighted face normals summed over all vertices that share a position (bit-identical),
// normalized; one per corner. A position whose faces cancel gets the first face's normal.
std::vector<glm::vec3> positionAveragedCornerNormals(const Mesh& mesh);

// The cage `extrudeMeshUnits` outside the low mesh along positionAveragedCornerNormals.
CageCorners extrudedCage(const Mesh& low, float extrudeMeshUnits);

// The cage from an explicit mesh. `lowAsRead` is the low mesh as read from its file (before
// tangents re-index it); the cage must have the same triangle count and the same index buffer.
// Errors name `cagePath`.
Result<CageCorners> explicitCage(const Mesh& lowAsRead, const Mesh& cage,
                                 const std::string& cagePath);

} // namespace meso
