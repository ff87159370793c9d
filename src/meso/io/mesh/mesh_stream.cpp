#include <meso/io/mesh/mesh_stream.h>

#include <meso/io/byte_stream.h>

#include <array>

namespace meso {

namespace {

constexpr uint64_t kMagic = 0x3268736d6f73656dull; // "mesomsh2"

// A material's scalars after its name, in one block (raw copies of plain fields).
struct MaterialScalars {
    glm::vec4 baseColorFactor;
    float metallicFactor, roughnessFactor;
    glm::vec3 emissiveFactor;
    float occlusionStrength, normalScale;
    int32_t alphaMode;
    float alphaCutoff;
};

// The textures of a material, in a fixed order.
template <class M>
auto texturesOf(M& m) {
    return std::array{
        &m.baseColorTexture, &m.metallicRoughnessTexture, &m.metallicTexture,  &m.roughnessTexture,
        &m.emissiveTexture,  &m.opacityTexture,           &m.occlusionTexture, &m.normalTexture};
}

void writeMaterial(ByteWriter& w, const MeshMaterial& m) {
    w.string(m.name);
    const MaterialScalars s{m.baseColorFactor,    m.metallicFactor,    m.roughnessFactor,
                            m.emissiveFactor,     m.occlusionStrength, m.normalScale,
                            int32_t(m.alphaMode), m.alphaCutoff};
    w.raw(&s, sizeof s);
    for (const MaterialTexture* t : texturesOf(m)) {
        w.string(t->path);
        w.array(t->bytes);
        const int32_t uvSet = t->uvSet;
        w.raw(&uvSet, sizeof uvSet);
        w.raw(&t->offset, sizeof t->offset);
        w.raw(&t->scale, sizeof t->scale);
        w.raw(&t->rotation, sizeof t->rotation);
    }
}

bool readMaterial(ByteReader& r, MeshMaterial& m) {
    MaterialScalars s{};
    if (!r.string(m.name) || !r.raw(&s, sizeof s)) return false;
    if (s.alphaMode < 0 || s.alphaMode > int32_t(AlphaMode::kBlend)) return false;
    m.baseColorFactor = s.baseColorFactor, m.metallicFactor = s.metallicFactor;
    m.roughnessFactor = s.roughnessFactor, m.emissiveFactor = s.emissiveFactor;
    m.occlusionStrength = s.occlusionStrength, m.normalScale = s.normalScale;
    m.alphaMode = AlphaMode(s.alphaMode), m.alphaCutoff = s.alphaCutoff;
    for (MaterialTexture* t : texturesOf(m)) {
        int32_t uvSet = 0;
        if (!r.string(t->path) || !r.array(t->bytes) || !r.raw(&uvSet, sizeof uvSet) ||
            !r.raw(&t->offset, sizeof t->offset) || !r.raw(&t->scale, sizeof t->scale) ||
            !r.raw(&t->rotation, sizeof t->rotation))
            return false;
        t->uvSet = uvSet;
    }
    return true;
}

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
    for (const MeshMaterial& m : mesh.materials) writeMaterial(w, m);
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
    for (MeshMaterial& m : mesh.materials) ok = ok && readMaterial(r, m);
    ok = ok && r.array(mesh.triangleMaterial) && r.count(n) && n <= bytes.size();
    if (ok) mesh.colorSets.resize(n);
    for (auto& set : mesh.colorSets) ok = ok && r.array(set);
    if (!ok || !r.done()) return inputError(path, "the mesh importer handed back a damaged mesh");
    return mesh;
}

} // namespace meso
