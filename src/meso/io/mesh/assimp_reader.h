// Every mesh format meso does not read itself (FBX, DAE, 3DS, Blender, X, ...) goes through
// Assimp. Assimp is a large parser meso cannot vouch for (damaged files have crashed it, aborted
// it on assertions and hung it), so readMeshAssimpIsolated runs it in meso's reader process
// (isolation/image_reader_process.h), which hands the Mesh back as the images it reads: a crash
// or a hang there becomes one input Error, never the end of meso. The formats meso reads
// itself (OBJ, PLY, STL, glTF) never reach the reader.
#pragma once

#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <span>
#include <string>

namespace meso {

// Reads the file through Assimp in this process: triangulated, node transforms baked in, the
// file's vertex order kept; aiMesh names become parts, aiMaterial names, diffuse colours and
// diffuse textures materials. For tests and the benchmark; meso itself reads isolated.
Result<Mesh> readMeshAssimp(const std::string& path);

// readMeshAssimp in meso's reader process, which is killed after `timeoutSeconds` (0: a limit
// that grows with the file's size, a minute for a small file).
Result<Mesh> readMeshAssimpIsolated(const std::string& path, double timeoutSeconds = 0);

// A file's bytes held in memory through Assimp in the reader process (which gets them as a
// memory file's descriptor), the importer chosen by `extension`; `name` names it in errors.
Result<Mesh> readMeshBytesAssimpIsolated(std::span<const char> bytes, const std::string& extension,
                                         const std::string& name);

// True for the extensions Assimp reads (".fbx", ".dae", ...), meso's own included.
bool isAssimpExtension(const std::string& extension);

} // namespace meso
