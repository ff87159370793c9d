#include <meso/io/mesh_io.h>

#include <meso/core/text.h>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

namespace meso {

namespace {

Status checkReadable(const std::string& path) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) return inputError(path, "file not found");
    if (std::filesystem::is_directory(path, error)) return inputError(path, "is a directory");
    std::ifstream probe(path, std::ios::binary);
    if (!probe) return inputError(path, "cannot open file");
    return {};
}

// Open-addressing map from an OBJ corner's (v, vt, vn) index triple to a meso vertex: the OBJ
// path's hot spot, several times faster than std::unordered_map on million-triangle files.
class CornerMap {
public:
    explicit CornerMap(size_t expected) {
        size_t capacity = 64;
        while (capacity < expected * 2) capacity *= 2;
        mSlots.assign(capacity, Slot{});
        mMask = capacity - 1;
    }
    // Returns the vertex for the key, inserting `next` if the key is new (then inserted = true).
    uint32_t find(int v, int vt, int vn, uint32_t next, bool& inserted) {
        uint64_t h = uint64_t(uint32_t(v)) * 0x9E3779B97F4A7C15ull ^
                     uint64_t(uint32_t(vt)) * 0xC2B2AE3D27D4EB4Full ^
                     uint64_t(uint32_t(vn)) * 0x165667B19E3779F9ull;
        for (size_t i = size_t(h ^ (h >> 29)) & mMask;; i = (i + 1) & mMask) {
            Slot& s = mSlots[i];
            if (s.vertex == kEmpty) {
                s = Slot{v, vt, vn, next};
                inserted = true;
                return next;
            }
            if (s.v == v && s.vt == vt && s.vn == vn) {
                inserted = false;
                return s.vertex;
            }
        }
    }

private:
    static constexpr uint32_t kEmpty = 0xFFFFFFFFu;
    struct Slot {
        int v = 0, vt = 0, vn = 0;
        uint32_t vertex = kEmpty;
    };
    std::vector<Slot> mSlots;
    size_t mMask = 0;
};

} // namespace

bool isReadableMeshExtension(const std::string& path) {
    static const char* kExtensions[] = {".obj", ".ply", ".fbx", ".gltf", ".glb", ".stl"};
    const std::string ext = lowerExtension(path);
    return std::any_of(std::begin(kExtensions), std::end(kExtensions),
                       [&](const char* e) { return ext == e; });
}

// tinyobjloader reads "nan" or "1.#INF" as 0 without a word; meso refuses such files. Vertex
// lines may hold only numbers, so any letter other than an exponent marks a bad coordinate.
// Streams the file in blocks with a small state machine, so it costs one pass over the bytes.
Status checkObjCoordinates(const std::string& path) {
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) return inputError(path, "cannot open file");
    std::vector<char> block(1 << 22);
    enum class State { kLineStart, kAfterV, kVertexLine, kOtherLine } state = State::kLineStart;
    size_t line = 1;
    size_t got = 0;
    while ((got = std::fread(block.data(), 1, block.size(), file)) > 0) {
        for (size_t i = 0; i < got; ++i) {
            const char c = block[i];
            if (c == '\n') {
                state = State::kLineStart;
                ++line;
                continue;
            }
            switch (state) {
            case State::kLineStart: state = c == 'v' ? State::kAfterV : State::kOtherLine; break;
            case State::kAfterV:
                state = c == ' ' || c == '\t' || c == 'n' || c == 't' ? State::kVertexLine
                                                                      : State::kOtherLine;
                break;
            case State::kVertexLine:
                if (std::isalpha(static_cast<unsigned char>(c)) && c != 'e' && c != 'E') {
                    std::fclose(file);
                    return inputError(path, "NaN or infinite position",
                                      "line " + std::to_string(line));
                }
                break;
            case State::kOtherLine: break;
            }
        }
    }
    std::fclose(file);
    return {};
}

Result<Mesh> readObjTinyObj(const std::string& path) {
    MESO_TRY(checkReadable(path));
    MESO_TRY(checkObjCoordinates(path));
    // Polygons are fan-triangulated here, (0, i, i+1) as OBJ exporters intend, rather than by
    // tinyobjloader's own splitting.
    tinyobj::ObjReaderConfig config;
    config.triangulate = false;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(path, config)) {
        std::string why = reader.Error();
        std::replace(why.begin(), why.end(), '\n', ' ');
        while (!why.empty() && why.back() == ' ') why.pop_back();
        return inputError(path, "cannot parse OBJ" + (why.empty() ? "" : ": " + why));
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    std::vector<tinyobj::index_t> fan;
    for (const auto& shape : reader.GetShapes()) {
        size_t offset = 0;
        for (const unsigned char sides : shape.mesh.num_face_vertices) {
            const tinyobj::index_t* face = &shape.mesh.indices[offset];
            for (unsigned k = 1; k + 1 < sides; ++k) {
                fan.push_back(face[0]);
                fan.push_back(face[k]);
                fan.push_back(face[k + 1]);
            }
            offset += sides;
        }
    }
    const size_t cornerCount = fan.size();
    if (cornerCount == 0) return inputError(path, "mesh has no triangles");

    const int positionCount = int(attrib.vertices.size() / 3);
    const int normalCount = int(attrib.normals.size() / 3);
    const int uvCount = int(attrib.texcoords.size() / 2);
    bool anyNormal = false, anyUv = false;
    for (const tinyobj::index_t& idx : fan) {
        if (idx.vertex_index < 0 || idx.vertex_index >= positionCount)
            return inputError(path, "vertex index out of range");
        if (idx.normal_index >= normalCount || idx.texcoord_index >= uvCount)
            return inputError(path, "normal or UV index out of range");
        anyNormal |= idx.normal_index >= 0;
        anyUv |= idx.texcoord_index >= 0;
    }

    Mesh mesh;
    mesh.indices.reserve(cornerCount);
    CornerMap corners(cornerCount);
    std::vector<glm::vec2> uvs;
    for (const tinyobj::index_t& idx : fan) {
        bool inserted = false;
        const uint32_t vertex = corners.find(idx.vertex_index, idx.texcoord_index, idx.normal_index,
                                             uint32_t(mesh.positions.size()), inserted);
        mesh.indices.push_back(vertex);
        if (!inserted) continue;
        const float* p = &attrib.vertices[3 * size_t(idx.vertex_index)];
        mesh.positions.emplace_back(p[0], p[1], p[2]);
        if (anyNormal) {
            if (idx.normal_index >= 0) {
                const float* n = &attrib.normals[3 * size_t(idx.normal_index)];
                mesh.normals.emplace_back(n[0], n[1], n[2]);
            } else {
                mesh.normals.emplace_back(0.0f); // filled below from the faces
            }
        }
        if (anyUv) {
            if (idx.texcoord_index >= 0) {
                const float* t = &attrib.texcoords[2 * size_t(idx.texcoord_index)];
                uvs.emplace_back(t[0], t[1]);
            } else {
                uvs.emplace_back(0.0f);
            }
        }
    }
    if (anyUv) mesh.uvSets.push_back(std::move(uvs));
    if (anyNormal) {
        // Corners without a normal take the area-weighted face normal sum.
        bool missing = false;
        for (const glm::vec3& n : mesh.normals) missing |= n == glm::vec3(0.0f);
        if (missing) {
            const std::vector<glm::vec3> computed = computeVertexNormals(mesh);
            for (size_t i = 0; i < mesh.normals.size(); ++i)
                if (mesh.normals[i] == glm::vec3(0.0f)) mesh.normals[i] = computed[i];
        }
    }
    MESO_TRY(validateMesh(mesh, path));
    return mesh;
}

Result<Mesh> readMeshAssimp(const std::string& path) {
    MESO_TRY(checkReadable(path));
    Assimp::Importer importer;
    // Keep the file's triangulation and vertex order: no joining, no optimisation, only the
    // node transforms baked in so that a scene becomes one mesh.
    const aiScene* scene = importer.ReadFile(
        path, aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType);
    if (!scene || !scene->mRootNode) {
        std::string why = importer.GetErrorString();
        std::replace(why.begin(), why.end(), '\n', ' ');
        return inputError(path, "cannot read mesh" + (why.empty() ? "" : ": " + why));
    }
    Mesh mesh;
    bool allNormals = true, allTangents = true;
    unsigned uvSetCount = AI_MAX_NUMBER_OF_TEXTURECOORDS;
    size_t triangleMeshes = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* am = scene->mMeshes[m];
        if (!(am->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        ++triangleMeshes;
        allNormals &= am->HasNormals();
        allTangents &= am->HasTangentsAndBitangents();
        unsigned sets = 0;
        while (sets < AI_MAX_NUMBER_OF_TEXTURECOORDS && am->HasTextureCoords(sets)) ++sets;
        uvSetCount = std::min(uvSetCount, sets);
    }
    if (triangleMeshes == 0) return inputError(path, "mesh has no triangles");
    mesh.uvSets.resize(uvSetCount);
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
        }
        for (unsigned f = 0; f < am->mNumFaces; ++f) {
            const aiFace& face = am->mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (int k = 0; k < 3; ++k) mesh.indices.push_back(base + face.mIndices[k]);
        }
    }
    if (!(allTangents && allNormals)) mesh.tangents.clear();
    MESO_TRY(validateMesh(mesh, path));
    return mesh;
}

Result<Mesh> readMesh(const std::string& path) {
    if (!isReadableMeshExtension(path))
        return inputError(path,
                          "unknown mesh extension (use .obj, .ply, .fbx, .gltf, .glb or .stl)");
    if (lowerExtension(path) == ".obj") return readObjTinyObj(path);
    return readMeshAssimp(path);
}

} // namespace meso
