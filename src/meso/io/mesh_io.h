// Mesh import: OBJ through tinyobjloader (fast: see README's notes on dependencies), PLY, FBX,
// glTF/GLB and STL through Assimp. Every reader returns a validated Mesh (mesh/mesh.h) or an
// Error naming the file and the problem.
#pragma once

#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <string>

namespace meso {

Result<Mesh> readMesh(const std::string& path);

// The two paths, exposed for the benchmark and tests.
Result<Mesh> readObjTinyObj(const std::string& path);
Result<Mesh> readMeshAssimp(const std::string& path);

bool isReadableMeshExtension(const std::string& path);

} // namespace meso
