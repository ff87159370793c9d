// The MikkTSpace reference, run through node: the npm package `mikktspace` (a WebAssembly build
// of the reference implementation) driven by tests/reference/mikktspace_reference.js. Used by
// the reference tests and the benchmark; never by the tools themselves.
#pragma once

#include <meso/core/result.h>
#include <meso/tangent/tangent_space.h>

#include <glm/glm.hpp>

#include <span>
#include <string>
#include <vector>

namespace meso {

// A triangle mesh with one entry per corner (the unwelded form the reference takes).
struct CornerSoup {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> uvs;
};

// The view's corners, flattened (triangles only: faceSizes must be empty).
CornerSoup toCornerSoup(const TangentMeshView& mesh);

struct ReferenceRun {
    std::vector<std::vector<glm::vec4>> tangents; // per mesh, per corner
    std::vector<double> seconds;                  // per mesh, wall time inside generateTangents
    std::vector<double> cpuSeconds;               // per mesh, node's CPU time (user + system) there
};

// Empty when node and the npm package under `referenceDir` (tests/reference) are usable,
// otherwise why not (for a test's skip message).
std::string mikkTSpaceReferenceMissing(const std::string& referenceDir);

// Runs the reference on every mesh in one node process, exchanging binary files in
// `scratchDir` (created if needed). Errors: node failing or output of the wrong size.
Result<ReferenceRun> runMikkTSpaceReference(std::span<const CornerSoup> meshes,
                                            const std::string& referenceDir,
                                            const std::string& scratchDir);

} // namespace meso
