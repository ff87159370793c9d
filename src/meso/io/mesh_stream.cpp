#include <meso/io/mesh_stream.h>

#include <meso/io/byte_stream.h>

namespace meso {

namespace {

constexpr uint64_t kMagic = 0x3168736d6f73656dull; // "mesomsh1"

} // namespace

std::vector<char> encodeMesh(const Mesh& mesh) {
    std::vector<char> out;
    ByteWriter w(out);
    w.count(kMagic);
    w.array(mesh.positions);
    w.array(mesh.normals);
    w.count(mesh.uvSets.size());
    for (const auto& set : mesh.uvSets) w.array(set);
    w.array(mesh.tangents);
    w.array(mesh.indices);
    w.count(mesh.partNames.size());
    for (const std::string& name : mesh.partNames) w.string(name);
    w.array(mesh.trianglePart);
    w.count(mesh.materials.size());
    for (const MeshMaterial& m : mesh.materials) {
        w.string(m.name);
        w.raw(&m.baseColorFactor, sizeof m.baseColorFactor);
        w.string(m.baseColorTexture);
        w.array(m.baseColorTextureBytes);
    }
    w.array(mesh.triangleMaterial);
    w.count(mesh.colorSets.size());
    for (const auto& set : mesh.colorSets) w.array(set);
    return out;
}

Result<Mesh> decodeMesh(std::span<const char> bytes, const std::string& path) {
    ByteReader r(bytes);
    Mesh mesh;
    uint64_t magic = 0, n = 0;
    bool ok = r.count(magic) && magic == kMagic && r.array(mesh.positions) &&
              r.array(mesh.normals) && r.count(n) && n <= bytes.size();
    if (ok) mesh.uvSets.resize(n);
    for (auto& set : mesh.uvSets) ok = ok && r.array(set);
    ok = ok && r.array(mesh.tangents) && r.array(mesh.indices) && r.count(n) && n <= bytes.size();
    if (ok) mesh.partNames.resize(n);
    for (std::string& name : mesh.partNames) ok = ok && r.string(name);
    ok = ok && r.array(mesh.trianglePart) && r.count(n) && n <= bytes.size();
    if (ok) mesh.materials.resize(n);
    for (MeshMaterial& m : mesh.materials)
        ok = ok && r.string(m.name) && r.raw(&m.baseColorFactor, sizeof m.baseColorFactor) &&
             r.string(m.baseColorTexture) && r.array(m.baseColorTextureBytes);
    ok = ok && r.array(mesh.triangleMaterial) && r.count(n) && n <= bytes.size();
    if (ok) mesh.colorSets.resize(n);
    for (auto& set : mesh.colorSets) ok = ok && r.array(set);
    if (!ok || !r.done()) return inputError(path, "the mesh importer handed back a damaged mesh");
    return mesh;
}

} // namespace meso
