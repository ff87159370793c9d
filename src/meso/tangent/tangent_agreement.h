// How far two sets of tangent frames disagree: the measure meso's tests use against the
// MikkTSpace reference and `meso info` reports for a file's own tangents.
#pragma once

#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <glm/glm.hpp>

#include <span>
#include <vector>

namespace meso {

struct TangentAgreement {
    size_t compared = 0;        // corners whose two tangents both have nonzero xyz
    size_t zeroLength = 0;      // corners where one side's xyz is (0, 0, 0): not compared
    size_t signMismatches = 0;  // corners whose w signs differ (counted over all corners)
    double maxAngleRadians = 0; // largest angle between the xyz directions
    size_t worstCorner = 0;     // the corner with that angle
};

// Compares per-corner tangents a[i] with b[i] (equal sizes): the angle between the xyz
// directions (computed in double, so 1e-7 rad is resolvable) and whether the signs of w agree.
TangentAgreement compareTangents(std::span<const glm::vec4> a, std::span<const glm::vec4> b);

// The agreement of a mesh's own per-vertex tangents with meso's MikkTSpace tangents for its
// normals and UV set `uvSet`, corner by corner. Errors: no tangents, no UVs, no normals (MikkTSpace
// tangents are defined for the normals they were built with), NaN attributes.
Result<TangentAgreement> agreementWithMikkTSpace(const Mesh& mesh, int uvSet = 0,
                                                 const std::string& path = {});

} // namespace meso
