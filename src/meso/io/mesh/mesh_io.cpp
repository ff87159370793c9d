#include <meso/io/mesh/mesh_io.h>

#include <meso/core/text.h>
#include <meso/io/mesh/assimp_backend.h>
#include <meso/io/mesh/assimp_reader.h>
#include <meso/io/mesh/gltf_reader.h>
#include <meso/io/image/image_io.h>
#include <meso/io/mesh/obj_reader.h>
#include <meso/io/mesh/ply_reader.h>
#include <meso/io/mesh/stl_reader.h>

#include <algorithm>

namespace meso {

bool isReadableMeshExtension(const std::string& path) {
    const std::string ext = lowerExtension(path);
    for (const char* own : {".obj", ".ply", ".stl", ".gltf", ".glb"})
        if (ext == own) return true;
    // Images are never meshes: answered without loading the Assimp module.
    if (isWritableImageExtension(path) || ext == ".jpg" || ext == ".jpeg") return false;
    return isAssimpExtension(ext);
}

Result<Mesh> readMesh(const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (ext == ".obj") return readObj(path);
    if (ext == ".ply") return readPly(path);
    if (ext == ".stl") return readStl(path);
    if (ext == ".gltf" || ext == ".glb") return readGltf(path);
    if (isAssimpExtension(ext)) return readMeshAssimpIsolated(path);
    if (Result<const AssimpBackend*> assimp = assimpBackend(path); !assimp) return assimp.error();
    return inputError(path, "unknown mesh extension (use .obj, .ply, .stl, .gltf, .glb, .fbx, "
                            ".dae, .3ds or another format Assimp reads)");
}

Result<Mesh> readMeshBytes(std::span<const char> bytes, const std::string& extension,
                           const std::string& name) {
    // "ply", ".PLY" and "scan.ply" all name PLY.
    // (A name of its own in front: a lone ".ply" would be a stem without an extension.)
    const std::string ext =
        lowerExtension((extension.find('.') == std::string::npos ? "mesh." : "mesh") + extension);
    if (ext == ".obj") return parseObj(bytes, name);
    if (ext == ".ply") return parsePly(bytes, name);
    if (ext == ".stl") return parseStl(bytes, name);
    if (ext == ".gltf" || ext == ".glb") return parseGltf(bytes, name);
    if (isAssimpExtension(ext)) return readMeshBytesAssimpIsolated(bytes, ext, name);
    if (Result<const AssimpBackend*> assimp = assimpBackend(name); !assimp) return assimp.error();
    return inputError(name, "unknown mesh format '" + extension + "'");
}

} // namespace meso
