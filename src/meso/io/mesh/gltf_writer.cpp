#include <meso/io/mesh/gltf_writer.h>

#include <meso/core/atomic_file.h>

#include <nlohmann/json.hpp>
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_INCLUDE_JSON
#include <tiny_gltf.h>

#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

namespace meso {

namespace {

// Appends `bytes` to the single buffer as a new view (4-byte aligned) and returns its index.
int addView(tinygltf::Model& model, const void* bytes, size_t size, int target) {
    std::vector<unsigned char>& data = model.buffers[0].data;
    while (data.size() % 4) data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = size;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), p, p + size);
    model.bufferViews.push_back(view);
    return int(model.bufferViews.size() - 1);
}

template <class Vec>
int addAccessor(tinygltf::Model& model, const std::vector<Vec>& values, int type, bool bounds) {
    tinygltf::Accessor accessor;
    accessor.bufferView =
        addView(model, values.data(), values.size() * sizeof(Vec), TINYGLTF_TARGET_ARRAY_BUFFER);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.count = values.size();
    accessor.type = type;
    if (bounds) {
        Vec lo(1e30f), hi(-1e30f);
        for (const Vec& v : values) {
            lo = glm::min(lo, v);
            hi = glm::max(hi, v);
        }
        for (int k = 0; k < Vec::length(); ++k) {
            accessor.minValues.push_back(lo[k]);
            accessor.maxValues.push_back(hi[k]);
        }
    }
    model.accessors.push_back(accessor);
    return int(model.accessors.size() - 1);
}

// The images and textures of the material, one per distinct file, all sampled with one
// trilinear repeating sampler.
struct TextureTable {
    tinygltf::Model& model;
    bool binary;
    std::filesystem::path base; // the glTF file's folder, for relative URIs
    const std::map<std::string, std::string>& stagedTextures;
    std::map<std::string, int> byPath;

    // The texture index of `file`, added on first use; -1 for an empty path.
    Result<int> add(const std::string& file) {
        if (file.empty()) return -1;
        if (const auto found = byPath.find(file); found != byPath.end()) return found->second;
        std::string ext = std::filesystem::path(file).extension().string();
        for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
        if (ext != ".png" && ext != ".jpg" && ext != ".jpeg")
            return outputError(file, "a glTF texture must be a .png or .jpg image");
        tinygltf::Image image;
        if (binary) {
            const auto staged = stagedTextures.find(file);
            std::ifstream in(staged == stagedTextures.end() ? file : staged->second,
                             std::ios::binary);
            if (!in) return inputError(file, "cannot read the texture to embed it");
            const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), {});
            image.bufferView = addView(model, bytes.data(), bytes.size(), 0);
            model.bufferViews.back().target = 0; // images have no target
            image.mimeType = ext == ".png" ? "image/png" : "image/jpeg";
        } else {
            image.uri = std::filesystem::relative(file, base.empty() ? "." : base).generic_string();
        }
        model.images.push_back(image);
        if (model.samplers.empty()) {
            tinygltf::Sampler sampler;
            sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
            sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
            model.samplers.push_back(sampler);
        }
        tinygltf::Texture texture;
        texture.source = int(model.images.size() - 1);
        texture.sampler = 0;
        model.textures.push_back(texture);
        return byPath[file] = int(model.textures.size() - 1);
    }
};

} // namespace

Status writeGltf(const std::string& path, const Mesh& mesh, const GltfWriteOptions& options) {
    const std::string ext = std::filesystem::path(path).extension().string();
    const bool binary = ext == ".glb" || ext == ".GLB";
    if (!binary && ext != ".gltf" && ext != ".GLTF")
        return outputError(path, "glTF output needs a .gltf or .glb extension");
    if (mesh.triangleCount() == 0) return outputError(path, "mesh has no triangles");

    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "meso " MESO_VERSION;
    model.buffers.emplace_back();

    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.attributes["POSITION"] = addAccessor(model, mesh.positions, TINYGLTF_TYPE_VEC3, true);
    if (mesh.hasNormals()) {
        std::vector<glm::vec3> normals(mesh.normals.size());
        for (size_t i = 0; i < normals.size(); ++i) {
            const float len = glm::length(mesh.normals[i]);
            normals[i] = len > 0 ? mesh.normals[i] / len : glm::vec3(0, 0, 1);
        }
        primitive.attributes["NORMAL"] = addAccessor(model, normals, TINYGLTF_TYPE_VEC3, false);
    }
    if (options.uvSet < int(mesh.uvSets.size())) {
        std::vector<glm::vec2> uvs = mesh.uvSets[size_t(options.uvSet)];
        for (glm::vec2& uv : uvs) uv.y = 1.0f - uv.y; // meso is v-up, glTF v-down
        primitive.attributes["TEXCOORD_0"] = addAccessor(model, uvs, TINYGLTF_TYPE_VEC2, false);
    }
    if (mesh.hasTangents() && mesh.hasNormals()) {
        std::vector<glm::vec4> tangents(mesh.tangents.size());
        for (size_t i = 0; i < tangents.size(); ++i) {
            glm::vec3 t(mesh.tangents[i]);
            const float len = glm::length(t);
            // glTF requires unit tangents; a degenerate one gets any vector orthogonal to N.
            if (len > 0) {
                t /= len;
            } else {
                const glm::vec3 n = mesh.normals[i];
                t = glm::normalize(
                    glm::cross(std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0), n));
            }
            tangents[i] = glm::vec4(t, mesh.tangents[i].w < 0 ? -1.0f : 1.0f);
        }
        primitive.attributes["TANGENT"] = addAccessor(model, tangents, TINYGLTF_TYPE_VEC4, false);
    }
    {
        tinygltf::Accessor indices;
        indices.bufferView = addView(model, mesh.indices.data(), mesh.indices.size() * 4,
                                     TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        indices.count = mesh.indices.size();
        indices.type = TINYGLTF_TYPE_SCALAR;
        model.accessors.push_back(indices);
        primitive.indices = int(model.accessors.size() - 1);
    }

    tinygltf::Material material;
    const GltfMaterial& m = options.material;
    material.name = m.name;
    material.pbrMetallicRoughness.baseColorFactor = {
        double(m.baseColorFactor.x), double(m.baseColorFactor.y), double(m.baseColorFactor.z),
        double(m.baseColorFactor.w)};
    material.pbrMetallicRoughness.metallicFactor = m.metallicFactor;
    material.pbrMetallicRoughness.roughnessFactor = m.roughnessFactor;
    material.emissiveFactor = {double(m.emissiveFactor.x), double(m.emissiveFactor.y),
                               double(m.emissiveFactor.z)};
    material.alphaMode = m.alphaMode == GltfAlphaMode::kMask    ? "MASK"
                         : m.alphaMode == GltfAlphaMode::kBlend ? "BLEND"
                                                                : "OPAQUE";
    if (m.alphaMode == GltfAlphaMode::kMask) material.alphaCutoff = m.alphaCutoff;
    material.doubleSided = m.doubleSided;
    TextureTable textures{
        model, binary, std::filesystem::path(path).parent_path(), options.stagedTextures, {}};
    Result<int> index = textures.add(m.baseColorTexture);
    if (!index) return index.error();
    material.pbrMetallicRoughness.baseColorTexture.index = *index;
    if (!(index = textures.add(m.metallicRoughnessTexture))) return index.error();
    material.pbrMetallicRoughness.metallicRoughnessTexture.index = *index;
    if (!(index = textures.add(m.normalTexture))) return index.error();
    material.normalTexture.index = *index;
    if (!(index = textures.add(m.occlusionTexture))) return index.error();
    material.occlusionTexture.index = *index;
    if (!(index = textures.add(m.emissiveTexture))) return index.error();
    material.emissiveTexture.index = *index;
    model.materials.push_back(material);
    primitive.material = 0;

    tinygltf::Mesh gltfMesh;
    gltfMesh.name = "mesh";
    gltfMesh.primitives.push_back(primitive);
    model.meshes.push_back(gltfMesh);
    tinygltf::Node node;
    node.mesh = 0;
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes.push_back(0);
    model.scenes.push_back(scene);
    model.defaultScene = 0;

    AtomicFile file(path);
    tinygltf::TinyGLTF writer;
    // embedImages = false (textures are buffer views or external files), embedBuffers =
    // true (data URI in .gltf, the BIN chunk in .glb), prettyPrint for .gltf.
    if (!writer.WriteGltfSceneToFile(&model, file.temporaryPath().string(), false, true, !binary,
                                     binary))
        return outputError(path, "cannot write glTF");
    return file.commit();
}

} // namespace meso
