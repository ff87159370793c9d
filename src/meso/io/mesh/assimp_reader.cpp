#include <meso/io/mesh/assimp_reader.h>

#include <meso/io/mesh/assimp_backend.h>
#include <meso/io/isolation/child_reader.h>
#include <meso/io/mapped_file.h>
#include <meso/io/isolation/module_loader.h>

// Defined where a program links the module's source itself (the fuzz targets): then no module
// is loaded. The module proper keeps its copy to itself (RTLD_LOCAL), so this stays null in meso.
extern "C" const meso::AssimpBackend* meso_assimp_backend() __attribute__((weak));

namespace meso {

Result<const AssimpBackend*> assimpBackend(const std::string& pathForErrors) {
    if (meso_assimp_backend) return meso_assimp_backend();
#ifdef MESO_ASSIMP_MODULE_BUILD_PATH
    const char* buildPath = MESO_ASSIMP_MODULE_BUILD_PATH;
#else
    const char* buildPath = nullptr;
#endif
    const LoadedModule& loaded = loadModule(
        {"meso_assimp.so", "meso_assimp_backend", "MESO_ASSIMP_MODULE", buildPath, "Assimp"},
        kAssimpBackendVersion);
    if (!loaded.table) return Error{pathForErrors, {}, loaded.problem, ErrorKind::kMissingFeature};
    return static_cast<const AssimpBackend*>(loaded.table);
}

bool isAssimpExtension(const std::string& extension) {
    const Result<const AssimpBackend*> backend = assimpBackend({});
    if (backend) return (*backend)->readsExtension(extension);
    // Without the module, the formats artists exchange most are still known as meshes, so that
    // reading one says the module is missing rather than that the file is no image.
    for (const char* known : {".fbx", ".dae", ".3ds", ".blend", ".off", ".x", ".lwo", ".ase",
                              ".ms3d", ".3mf", ".x3d", ".dxf", ".ifc"})
        if (extension == known) return true;
    return false;
}

Result<Mesh> readMeshAssimp(const std::string& path) {
    MESO_TRY(checkReadableFile(path)); // the precise message for a missing or unreadable file
    const Result<const AssimpBackend*> backend = assimpBackend(path);
    if (!backend) return backend.error();
    Result<Mesh> mesh = (*backend)->readMesh(path);
    if (mesh) MESO_TRY(validateMesh(*mesh, path));
    return mesh;
}

Result<Mesh> readMeshAssimpIsolated(const std::string& path, double timeoutSeconds) {
    // Loaded here, in meso, so that a missing module is one clear error and the child's copy
    // of this process has it already.
    if (const Result<const AssimpBackend*> backend = assimpBackend(path); !backend)
        return backend.error();
    return readMeshInChild(path, readMeshAssimp, "the Assimp importer", timeoutSeconds);
}

Result<Mesh> readMeshBytesAssimpIsolated(std::span<const char> bytes, const std::string& extension,
                                         const std::string& name) {
    const Result<const AssimpBackend*> backend = assimpBackend(name);
    if (!backend) return backend.error();
    const AssimpBackend* assimp = *backend;
    // The child's copy of this process holds the bytes: nothing is written for it to read.
    return runMeshReaderInChild(
        name,
        [&]() -> Result<Mesh> {
            Result<Mesh> mesh = assimp->readMeshFromMemory(bytes, extension, name);
            if (mesh) MESO_TRY(validateMesh(*mesh, name));
            return mesh;
        },
        "the Assimp importer", 60.0 + 2.0 * double(bytes.size()) / 1e6);
}

} // namespace meso
