// Runs a mesh reader meso cannot vouch for in a forked child, which hands the Mesh (or its
// Error) back through a pipe: a crash, an abort or a hang in the child becomes one input Error
// naming the file, and the parent goes on. Costs one fork and one copy of the mesh.
#pragma once

#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <functional>
#include <string>

namespace meso {

using MeshFileReader = std::function<Result<Mesh>(const std::string& path)>;

// Calls reader(path) in a child process. `importer` names the reader in errors ("the Assimp
// importer crashed on this file (Segmentation fault)"). The child is killed after
// timeoutSeconds (0: a minute plus two seconds per MB of file).
Result<Mesh> readMeshInChild(const std::string& path, const MeshFileReader& reader,
                             const std::string& importer, double timeoutSeconds = 0);

// reader() in a child process, `path` naming what it reads in errors (a file, or bytes held in
// memory), killed after timeoutSeconds.
Result<Mesh> runMeshReaderInChild(const std::string& path,
                                  const std::function<Result<Mesh>()>& reader,
                                  const std::string& importer, double timeoutSeconds);

// What every reader child is allowed: a minute plus two seconds per MB of the file.
double defaultChildTimeout(const std::string& path);
// The errors for a child that ended by a signal (a waitpid status) or did not finish in time.
Error childCrashError(const std::string& path, const std::string& importer, int status);
Error childTimeoutError(const std::string& path, const std::string& importer, double seconds);

} // namespace meso
