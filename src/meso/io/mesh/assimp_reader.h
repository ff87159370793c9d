// Every mesh format meso does not read itself (FBX, DAE, 3DS, Blender, X, ...) goes through
// Assimp. Assimp is a large parser meso cannot vouch for (damaged files have crashed it, aborted
// it on assertions and hung it), so readMeshAssimpIsolated runs it in a forked child that hands
// the Mesh back through a pipe: a crash or a hang there becomes one input Error, never the end
// of meso. The formats meso reads itself (OBJ, PLY, STL, glTF) never pay for the fork.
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

// readMeshAssimp in a forked child. The child is killed after `timeoutSeconds` (0: a limit that
// grows with the file's size, a minute for a small file).
Result<Mesh> readMeshAssimpIsolated(const std::string& path, double timeoutSeconds = 0);

// A file's bytes held in memory through Assimp in a forked child, the importer chosen by
// `extension`; `name` names it in errors.
Result<Mesh> readMeshBytesAssimpIsolated(std::span<const char> bytes, const std::string& extension,
                                         const std::string& name);

// True for the extensions Assimp reads (".fbx", ".dae", ...), meso's own included.
bool isAssimpExtension(const std::string& extension);

} // namespace meso
