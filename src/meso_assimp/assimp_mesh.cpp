// meso_assimp.so: every mesh format meso does not read itself, through Assimp, loaded on
// first use (io/mesh/assimp_backend.h).
#include <meso/io/mesh/assimp_backend.h>

#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <filesystem>
#include <initializer_list>
#include <unordered_map>

namespace meso {

namespace {

// The first texture of the first type the material has, as a file beside the mesh ("*N" names
// a texture inside the file, which meso does not take from Assimp).
MaterialTexture textureOf(const aiMaterial* m, std::initializer_list<aiTextureType> types,
                          const std::string& path) {
    MaterialTexture out;
    for (aiTextureType type : types) {
        aiString texture;
        if (m->GetTexture(type, 0, &texture) != AI_SUCCESS || texture.length == 0) continue;
        if (texture.C_Str()[0] == '*') return out;
        out.path = (std::filesystem::path(path).parent_path() / texture.C_Str())
                       .lexically_normal()
                       .string();
        return out;
    }
    return out;
}

// Assimp's material keys in glTF's terms (mesh.h); FBX and the other formats Assimp reads.
MeshMaterial materialOf(const aiMaterial* m, const std::string& path) {
    MeshMaterial out;
    out.name = "default";
    out.metallicFactor = 0; // what FBX's Phong and Lambert materials are
    if (!m) return out;
    aiString name;
    if (m->Get(AI_MATKEY_NAME, name) == AI_SUCCESS && name.length > 0) out.name = name.C_Str();
    aiColor4D color;
    if (m->Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS ||
        m->Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS)
        out.baseColorFactor = glm::vec4(color.r, color.g, color.b, color.a);
    float value = 0;
    if (m->Get(AI_MATKEY_OPACITY, value) == AI_SUCCESS) out.baseColorFactor.w = value;
    if (m->Get(AI_MATKEY_METALLIC_FACTOR, value) == AI_SUCCESS) out.metallicFactor = value;
    if (m->Get(AI_MATKEY_ROUGHNESS_FACTOR, value) == AI_SUCCESS) out.roughnessFactor = value;
    aiColor3D emissive;
    if (m->Get(AI_MATKEY_COLOR_EMISSIVE, emissive) == AI_SUCCESS)
        out.emissiveFactor = glm::vec3(emissive.r, emissive.g, emissive.b);
    if (m->Get(AI_MATKEY_EMISSIVE_INTENSITY, value) == AI_SUCCESS) out.emissiveFactor *= value;
    out.baseColorTexture = textureOf(m, {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE}, path);
    out.metallicTexture = textureOf(m, {aiTextureType_METALNESS}, path);
    out.roughnessTexture = textureOf(m, {aiTextureType_DIFFUSE_ROUGHNESS}, path);
    out.emissiveTexture =
        textureOf(m, {aiTextureType_EMISSION_COLOR, aiTextureType_EMISSIVE}, path);
    if (!out.emissiveTexture.empty() && out.emissiveFactor == glm::vec3(0.0f))
        out.emissiveFactor = glm::vec3(1.0f);
    out.opacityTexture = textureOf(m, {aiTextureType_OPACITY}, path);
    out.occlusionTexture =
        textureOf(m, {aiTextureType_AMBIENT_OCCLUSION, aiTextureType_LIGHTMAP}, path);
    out.normalTexture = textureOf(m, {aiTextureType_NORMALS, aiTextureType_NORMAL_CAMERA}, path);
    if (out.baseColorFactor.w < 1 || !out.opacityTexture.empty()) out.alphaMode = AlphaMode::kBlend;
    return out;
}

// Keep the file's triangulation and vertex order: no joining, no optimisation, only the node
// transforms baked in so that a scene becomes one mesh.
constexpr unsigned kImportSteps =
    aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType;

Result<Mesh> meshOfScene(const Assimp::Importer& importer, const aiScene* scene,
                         const std::string& path);

Result<Mesh> readMesh(const std::string& path) {
    Assimp::Importer importer;
    return meshOfScene(importer, importer.ReadFile(path, kImportSteps), path);
}

Result<Mesh> readMeshFromMemory(std::span<const char> bytes, const std::string& extension,
                                const std::string& name) {
    Assimp::Importer importer;
    const std::string hint =
        extension.empty() || extension[0] != '.' ? extension : extension.substr(1);
    return meshOfScene(
        importer,
        importer.ReadFileFromMemory(bytes.data(), bytes.size(), kImportSteps, hint.c_str()), name);
}

Result<Mesh> meshOfScene(const Assimp::Importer& importer, const aiScene* scene,
                         const std::string& path) {
    if (!scene || !scene->mRootNode) {
        std::string why = importer.GetErrorString();
        std::replace(why.begin(), why.end(), '\n', ' ');
        return inputError(path, "cannot read mesh" + (why.empty() ? "" : ": " + why));
    }
    Mesh mesh;
    bool allNormals = true, allTangents = true, anyColor = false, anyName = false;
    unsigned uvSetCount = AI_MAX_NUMBER_OF_TEXTURECOORDS;
    size_t triangleMeshes = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* am = scene->mMeshes[m];
        if (!(am->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        ++triangleMeshes;
        allNormals &= am->HasNormals();
        allTangents &= am->HasTangentsAndBitangents();
        anyColor |= am->HasVertexColors(0);
        anyName |= am->mName.length > 0;
        unsigned sets = 0;
        while (sets < AI_MAX_NUMBER_OF_TEXTURECOORDS && am->HasTextureCoords(sets)) ++sets;
        uvSetCount = std::min(uvSetCount, sets);
    }
    if (triangleMeshes == 0) return inputError(path, "mesh has no triangles");
    mesh.uvSets.resize(uvSetCount);
    if (anyColor) mesh.colorSets.resize(1);
    std::unordered_map<std::string, uint32_t> partIds;
    std::unordered_map<unsigned, uint32_t> materialIds;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* am = scene->mMeshes[m];
        if (!(am->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        const uint32_t base = uint32_t(mesh.positions.size());
        for (unsigned v = 0; v < am->mNumVertices; ++v) {
            const aiVector3D& p = am->mVertices[v];
            mesh.positions.emplace_back(p.x, p.y, p.z);
            if (allNormals) {
                const aiVector3D& n = am->mNormals[v];
                mesh.normals.emplace_back(n.x, n.y, n.z);
            }
            for (unsigned s = 0; s < uvSetCount; ++s) {
                const aiVector3D& t = am->mTextureCoords[s][v];
                mesh.uvSets[s].emplace_back(t.x, t.y);
            }
            if (allTangents && allNormals) {
                const aiVector3D& t = am->mTangents[v];
                const aiVector3D& b = am->mBitangents[v];
                const glm::vec3 tangent(t.x, t.y, t.z), bitangent(b.x, b.y, b.z);
                // Assimp stores a bitangent, not glTF's sign: recover w = sign((N × T) · B).
                const float w =
                    glm::dot(glm::cross(mesh.normals.back(), tangent), bitangent) < 0 ? -1.f : 1.f;
                mesh.tangents.emplace_back(tangent, w);
            }
            if (anyColor) {
                const aiColor4D c =
                    am->HasVertexColors(0) ? am->mColors[0][v] : aiColor4D(1, 1, 1, 1);
                mesh.colorSets[0].emplace_back(c.r, c.g, c.b, c.a);
            }
        }
        const std::string part =
            am->mName.length > 0 ? am->mName.C_Str() : "mesh " + std::to_string(m);
        const auto [partId, newPart] = partIds.try_emplace(part, uint32_t(mesh.partNames.size()));
        if (newPart) mesh.partNames.push_back(part);
        const auto [materialId, newMaterial] =
            materialIds.try_emplace(am->mMaterialIndex, uint32_t(mesh.materials.size()));
        if (newMaterial)
            mesh.materials.push_back(materialOf(am->mMaterialIndex < scene->mNumMaterials
                                                    ? scene->mMaterials[am->mMaterialIndex]
                                                    : nullptr,
                                                path));
        for (unsigned f = 0; f < am->mNumFaces; ++f) {
            const aiFace& face = am->mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (int k = 0; k < 3; ++k) mesh.indices.push_back(base + face.mIndices[k]);
            mesh.trianglePart.push_back(partId->second);
            mesh.triangleMaterial.push_back(materialId->second);
        }
    }
    if (!(allTangents && allNormals)) mesh.tangents.clear();
    if (!anyName) mesh.partNames.clear(), mesh.trianglePart.clear();
    return mesh;
}

bool readsExtension(const std::string& extension) {
    static const Assimp::Importer importer;
    return !extension.empty() && importer.IsExtensionSupported(extension);
}

} // namespace

} // namespace meso

extern "C" __attribute__((visibility("default"))) const meso::AssimpBackend* meso_assimp_backend() {
    static const meso::AssimpBackend backend{meso::kAssimpBackendVersion, meso::readMesh,
                                             meso::readsExtension, meso::readMeshFromMemory};
    return &backend;
}
