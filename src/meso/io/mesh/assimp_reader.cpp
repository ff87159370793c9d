#include <meso/io/mesh/assimp_reader.h>

#include <meso/io/mesh/assimp_backend.h>
#include <meso/core/text.h>
#include <meso/io/isolation/image_reader_process.h>
#include <meso/io/isolation/memory_file.h>
#include <meso/io/mesh/mesh_stream.h>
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

namespace {

// The Mesh of the reader's reply, checked again here (a reader that went wrong gives an error,
// never a damaged mesh).
Result<Mesh> meshOfReply(Result<ImageReply> reply, const std::string& path) {
    if (!reply) return reply.error();
    if (reply->error) return *reply->error;
    Result<Mesh> mesh = decodeMesh(reply->mesh, path);
    if (mesh) MESO_TRY(validateMesh(*mesh, path));
    return mesh;
}

} // namespace

Result<Mesh> readMeshAssimpIsolated(const std::string& path, double timeoutSeconds) {
    MESO_TRY(checkReadableFile(path));
    return meshOfReply(askImageReader(ImageReaderOp::kReadMesh, path, timeoutSeconds,
                                      PixelCopy::kDirect, -1, lowerExtension(path)),
                       path);
}

Result<Mesh> readMeshBytesAssimpIsolated(std::span<const char> bytes, const std::string& extension,
                                         const std::string& name) {
    Result<MemoryFile> file = MemoryFile::holding(bytes, name);
    if (!file) return file.error();
    Result<Mesh> mesh =
        meshOfReply(askImageReader(ImageReaderOp::kReadMeshDescriptor, file->path(), 0,
                                   PixelCopy::kDirect, file->descriptor(), extension),
                    file->path());
    if (!mesh) return file->named(mesh.error(), name);
    return mesh;
}

} // namespace meso
