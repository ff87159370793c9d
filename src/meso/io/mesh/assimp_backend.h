// Assimp lives in a module, meso_assimp.so, loaded the first time a mesh format meso does not
// read itself is asked for (module_loader.h): linking Assimp (with Draco and minizip) into
// every meso process cost about 9 ms of start-up, a third of `meso --version`. Both sides are
// built from this tree by one compiler, so the table passes meso's own types.
#pragma once

#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <span>
#include <string>

namespace meso {

struct AssimpBackend {
    int version;
    // The file through Assimp in this process (assimp_reader.h says what it keeps); the
    // caller has checked that the file is readable and validates the Mesh.
    Result<Mesh> (*readMesh)(const std::string& path);
    // True for the extensions Assimp reads (".fbx", ".dae", ...), lower case with the dot.
    bool (*readsExtension)(const std::string& extension);
    // A file's bytes in memory, its importer chosen by `extension` (".fbx" or "fbx"); errors
    // name `name`.
    Result<Mesh> (*readMeshFromMemory)(std::span<const char> bytes, const std::string& extension,
                                       const std::string& name);
};

inline constexpr int kAssimpBackendVersion = 2;

// The loaded module's table: $MESO_ASSIMP_MODULE where set, else lib/meso/meso_assimp.so
// beside bin/, else the build tree's. A missing-feature error naming `pathForErrors` if none
// loads.
Result<const AssimpBackend*> assimpBackend(const std::string& pathForErrors);

} // namespace meso
