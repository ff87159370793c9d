// Mesh import by extension. meso reads OBJ (obj_reader.h, parallel), PLY (ply_reader.h), STL
// (stl_reader.h) and glTF / GLB (gltf_reader.h) itself; every other format Assimp reads (FBX,
// DAE, 3DS, Blender, ...) goes through Assimp in meso's reader process (assimp_reader.h), so that
// a file that crashes Assimp gives an Error, not a crash. Every reader returns a validated Mesh
// (mesh/mesh.h) or an Error naming the file and the problem.
#pragma once

#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <span>
#include <string>

namespace meso {

Result<Mesh> readMesh(const std::string& path);

// readMesh of a file's bytes held in memory (an archive member, a download), its format named by
// `extension` (".ply" or "ply"); `name` names it in errors and anchors the files it refers to
// (an OBJ's mtllib, a .gltf's buffers). meso's own formats parse the bytes where they are;
// Assimp's formats go to the reader process as a memory file.
Result<Mesh> readMeshBytes(std::span<const char> bytes, const std::string& extension,
                           const std::string& name);

bool isReadableMeshExtension(const std::string& path);

} // namespace meso
