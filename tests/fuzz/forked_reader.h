// The fuzz target's own isolation: each run of Assimp in a forked copy of the fuzzer, which hands
// the Mesh (or its Error) back through a pipe, so that a crash or hang inside Assimp costs one
// run, not the fuzzing. (meso itself reads through its reader process, image_reader_process.h.)
#pragma once

#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <functional>
#include <string>

namespace meso {

using MeshFileReader = std::function<Result<Mesh>(const std::string& path)>;

// reader(path) in a child process, killed after timeoutSeconds; `importer` names it in errors.
Result<Mesh> readMeshInChild(const std::string& path, const MeshFileReader& reader,
                             const std::string& importer, double timeoutSeconds);
Result<Mesh> runMeshReaderInChild(const std::string& path,
                                  const std::function<Result<Mesh>()>& reader,
                                  const std::string& importer, double timeoutSeconds);

} // namespace meso
