#include <meso/io/mesh/gltf_reader.h>

#include <meso/core/huge_pages.h>
#include <meso/core/parallel.h>
#include <meso/io/mapped_file.h>
#include <meso/io/mesh/glb_in_place.h>

#include <nlohmann/json.hpp>
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_INCLUDE_JSON
#include <tiny_gltf.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <optional>
#include <span>
#include <unordered_map>

namespace meso {

namespace {

constexpr uint32_t kNone = 0xFFFFFFFFu;

// memcpy on all cores, in fixed 4 MiB pieces: the first touch of a mapped file's pages and of
// fresh output pages costs more than the copy on a VM, and is spread over the threads too.
void parallelCopy(void* out, const void* in, size_t bytes) {
    constexpr size_t kPiece = size_t(4) << 20;
    parallelFor(bytes, kPiece, [&](size_t begin, size_t end) {
        std::memcpy(static_cast<char*>(out) + begin, static_cast<const char*>(in) + begin,
                    end - begin);
    });
}

// Images are decoded only when a bake needs them: an embedded one (a buffer view or a data:
// URI) keeps its encoded bytes in `image` for MaterialTexture::bytes, a file
// keeps its path.
bool keepEmbeddedImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                       const unsigned char* bytes, int size, void*) {
    if (image->bufferView >= 0 || image->uri.rfind("data:", 0) == 0)
        image->image.assign(bytes, bytes + std::max(0, size));
    return true;
}

double componentScale(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return 127.0;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 255.0;
    case TINYGLTF_COMPONENT_TYPE_SHORT: return 32767.0;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 65535.0;
    default: return 1.0;
    }
}

double readComponent(const unsigned char* p, int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return double(int8_t(*p));
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return double(*p);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v;
        std::memcpy(&v, p, 2);
        return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
    }
    case TINYGLTF_COMPONENT_TYPE_INT: {
        int32_t v;
        std::memcpy(&v, p, 4);
        return v;
    }
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float v;
        std::memcpy(&v, p, 4);
        return double(v);
    }
    case TINYGLTF_COMPONENT_TYPE_DOUBLE: {
        double v;
        std::memcpy(&v, p, 8);
        return v;
    }
    }
    return 0;
}

// A URI's %XX escapes decoded ("steel%20base.png" is "steel base.png"); other bytes as they are.
std::string percentDecoded(const std::string& uri) {
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        const auto hex = [](char c) {
            return c >= '0' && c <= '9'   ? c - '0'
                   : c >= 'a' && c <= 'f' ? c - 'a' + 10
                   : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                          : -1;
        };
        if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
            out += char(hex(uri[i + 1]) * 16 + hex(uri[i + 2]));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

class GltfMeshBuilder {
public:
    // `vertexBudget` caps the vertices instancing may make (a small file can name one big mesh
    // in many nodes).
    // `binChunk`, where not empty, is buffer 0's data in place (a GLB's BIN chunk that tinygltf
    // was not given: see parseGltf).
    GltfMeshBuilder(const tinygltf::Model& model, const std::string& path, size_t vertexBudget,
                    std::span<const unsigned char> binChunk = {})
        : mModel(model), mPath(path), mVisited(model.nodes.size(), false),
          mVertexBudget(vertexBudget) {
        for (const tinygltf::Buffer& b : model.buffers) mBuffers.emplace_back(b.data);
        if (!binChunk.empty() && !mBuffers.empty()) mBuffers[0] = binChunk;
    }

    // Where accessor `index`'s elements lie, every byte checked against its buffer view and
    // buffer; base is null for an accessor without a buffer view (all zeros).
    struct AccessorBytes {
        const tinygltf::Accessor* accessor = nullptr;
        const unsigned char* base = nullptr;
        size_t stride = 0;
        int components = 0, componentSize = 0;
    };
    Result<AccessorBytes> accessorBytes(int index, std::initializer_list<int> allowedComponents) {
        const std::string place = "accessor " + std::to_string(index);
        if (index < 0 || size_t(index) >= mModel.accessors.size())
            return inputError(mPath, "accessor index out of range", place);
        AccessorBytes out;
        const tinygltf::Accessor& a = mModel.accessors[size_t(index)];
        out.accessor = &a;
        out.components = tinygltf::GetNumComponentsInType(uint32_t(a.type));
        if (std::find(allowedComponents.begin(), allowedComponents.end(), out.components) ==
            allowedComponents.end())
            return inputError(mPath, "accessor has the wrong type", place);
        if (a.sparse.isSparse)
            return inputError(mPath, "sparse accessors are not supported", place);
        out.componentSize = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
        if (out.componentSize <= 0) return inputError(mPath, "bad accessor component type", place);
        const size_t elementSize = size_t(out.components) * size_t(out.componentSize);
        if (a.bufferView < 0) { // all zeros, by the specification
            if (a.count > mVertexBudget) return inputError(mPath, "accessor too large", place);
            return out;
        }
        if (size_t(a.bufferView) >= mModel.bufferViews.size())
            return inputError(mPath, "buffer view index out of range", place);
        const tinygltf::BufferView& view = mModel.bufferViews[size_t(a.bufferView)];
        if (view.buffer < 0 || size_t(view.buffer) >= mModel.buffers.size())
            return inputError(mPath, "buffer index out of range", place);
        const std::span<const unsigned char> buffer = mBuffers[size_t(view.buffer)];
        out.stride = view.byteStride ? view.byteStride : elementSize;
        if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset)
            return inputError(mPath, "buffer view outside its buffer", place);
        if (a.count > 0 &&
            (a.byteOffset > view.byteLength ||
             (a.count - 1) > (view.byteLength - a.byteOffset) / out.stride ||
             (a.count - 1) * out.stride + elementSize > view.byteLength - a.byteOffset))
            return inputError(mPath, "accessor outside its buffer view", place);
        out.base = buffer.data() + view.byteOffset + a.byteOffset;
        return out;
    }

    // Accessor `index` as one Vec per element (integers scaled to [0, 1] or [-1, 1] where
    // normalized; components the accessor lacks stay 1, so RGB colours get alpha 1).
    // `spare` elements of room are reserved past the end (POSITION: the ray scene pads the
    // positions with one vertex, which then needs no second copy of the array).
    template <class Vec>
    Result<std::vector<Vec>> attribute(int index, std::initializer_list<int> allowedComponents,
                                       size_t spare = 0) {
        Result<AccessorBytes> bytes = accessorBytes(index, allowedComponents);
        if (!bytes) return bytes.error();
        const tinygltf::Accessor& a = *bytes->accessor;
        if (!bytes->base) return std::vector<Vec>(a.count, Vec(0.0f));
        constexpr int kLength = Vec::length();
        const int components = bytes->components;
        std::vector<Vec> values;
        reserveHugePages(values, a.count + spare);
        values.assign(a.count, Vec(1.0f));
        float* out = values.empty() ? nullptr : &values[0][0];
        if (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT && components == kLength &&
            bytes->stride == sizeof(Vec)) {
            if (!values.empty()) parallelCopy(out, bytes->base, a.count * sizeof(Vec));
            return values;
        }
        const double scale = a.normalized ? componentScale(a.componentType) : 1.0;
        for (size_t e = 0; e < a.count; ++e)
            for (int k = 0; k < components && k < kLength; ++k) {
                const double v = readComponent(bytes->base + e * bytes->stride +
                                                   size_t(k * bytes->componentSize),
                                               a.componentType);
                out[e * kLength + size_t(k)] = float(a.normalized ? std::max(v / scale, -1.0) : v);
            }
        return values;
    }

    // The index accessor as exact unsigned integers (a float would lose those above 2^24).
    Result<std::vector<uint32_t>> indices(int index) {
        Result<AccessorBytes> bytes = accessorBytes(index, {1});
        if (!bytes) return bytes.error();
        const tinygltf::Accessor& a = *bytes->accessor;
        const int type = a.componentType;
        if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            return inputError(mPath, "indices are not unsigned integers");
        std::vector<uint32_t> out;
        assignHugePages(out, a.count, 0u);
        if (!bytes->base || a.count == 0) return out;
        if (bytes->componentSize == 4 && bytes->stride == 4) {
            parallelCopy(out.data(), bytes->base, 4 * a.count);
        } else {
            for (size_t i = 0; i < a.count; ++i)
                out[i] = uint32_t(readComponent(bytes->base + i * bytes->stride, type));
        }
        return out;
    }

    Status addNode(int nodeIndex, const glm::mat4& parent) {
        if (nodeIndex < 0 || size_t(nodeIndex) >= mModel.nodes.size())
            return inputError(mPath, "node index out of range");
        // The nodes must form a forest: a cycle would never end, a node shared by several
        // parents could multiply the work exponentially.
        if (mVisited[size_t(nodeIndex)])
            return inputError(mPath, "node hierarchy is not a tree",
                              "node " + std::to_string(nodeIndex));
        mVisited[size_t(nodeIndex)] = true;
        const tinygltf::Node& node = mModel.nodes[size_t(nodeIndex)];
        glm::mat4 local(1.0f);
        if (node.matrix.size() == 16) {
            for (int i = 0; i < 16; ++i) glm::value_ptr(local)[i] = float(node.matrix[size_t(i)]);
        } else {
            glm::mat4 t(1.0f), r(1.0f), s(1.0f);
            if (node.translation.size() == 3)
                t[3] = glm::vec4(float(node.translation[0]), float(node.translation[1]),
                                 float(node.translation[2]), 1.0f);
            if (node.rotation.size() == 4) {
                const glm::quat q(float(node.rotation[3]), float(node.rotation[0]),
                                  float(node.rotation[1]), float(node.rotation[2]));
                r = glm::mat4_cast(q);
            }
            if (node.scale.size() == 3)
                s = glm::mat4(glm::vec4(float(node.scale[0]), 0, 0, 0),
                              glm::vec4(0, float(node.scale[1]), 0, 0),
                              glm::vec4(0, 0, float(node.scale[2]), 0), glm::vec4(0, 0, 0, 1));
            local = t * r * s;
        }
        const glm::mat4 world = parent * local;
        if (node.mesh >= 0) {
            if (size_t(node.mesh) >= mModel.meshes.size())
                return inputError(mPath, "mesh index out of range",
                                  "node " + std::to_string(nodeIndex));
            const tinygltf::Mesh& m = mModel.meshes[size_t(node.mesh)];
            std::string part = !node.name.empty() ? node.name
                               : !m.name.empty()  ? m.name
                                                  : "node " + std::to_string(nodeIndex);
            mAnyName |= !node.name.empty() || !m.name.empty();
            for (const tinygltf::Primitive& p : m.primitives)
                MESO_TRY(addPrimitive(p, world, part));
        }
        for (const int child : node.children) MESO_TRY(addNode(child, world));
        return {};
    }

    Result<Mesh> finish() {
        if (mPrimitives.empty()) return inputError(mPath, "mesh has no triangles");
        // Attributes every primitive has are kept; the others are dropped, as one Mesh holds
        // one attribute layout.
        bool allNormals = true, allTangents = true, anyColor = false;
        size_t uvSets = 8;
        for (const Primitive& p : mPrimitives) {
            allNormals &= !p.normals.empty();
            allTangents &= !p.tangents.empty();
            anyColor |= !p.colors.empty();
            uvSets = std::min(uvSets, p.uvSets.size());
        }
        Mesh mesh;
        mesh.uvSets.resize(uvSets);
        if (anyColor) mesh.colorSets.resize(1);
        if (mPrimitives.size() == 1) { // the common case: moved, not copied
            Primitive& p = mPrimitives[0];
            mesh.positions = std::move(p.positions);
            if (allNormals) mesh.normals = std::move(p.normals);
            if (allTangents && allNormals) mesh.tangents = std::move(p.tangents);
            for (size_t s = 0; s < uvSets; ++s) mesh.uvSets[s] = std::move(p.uvSets[s]);
            if (anyColor) mesh.colorSets[0] = std::move(p.colors);
            mesh.indices = std::move(p.indices);
            const size_t triangles = mesh.indices.size() / 3;
            if (mAnyName) {
                mesh.partNames = {p.part};
                mesh.trianglePart.resize(triangles);
            }
            mesh.materials = {material(p.material)};
            mesh.triangleMaterial.resize(triangles);
            MESO_TRY(validateMesh(mesh, mPath));
            return mesh;
        }
        std::unordered_map<std::string, uint32_t> partIds;
        std::unordered_map<int, uint32_t> materialIds;
        for (Primitive& p : mPrimitives) {
            const size_t base = mesh.positions.size();
            if (base + p.positions.size() >= kNone)
                return inputError(mPath, "more than 4 billion vertices");
            mesh.positions.insert(mesh.positions.end(), p.positions.begin(), p.positions.end());
            if (allNormals)
                mesh.normals.insert(mesh.normals.end(), p.normals.begin(), p.normals.end());
            if (allTangents && allNormals)
                mesh.tangents.insert(mesh.tangents.end(), p.tangents.begin(), p.tangents.end());
            for (size_t s = 0; s < uvSets; ++s)
                mesh.uvSets[s].insert(mesh.uvSets[s].end(), p.uvSets[s].begin(), p.uvSets[s].end());
            if (anyColor) {
                if (p.colors.empty()) p.colors.assign(p.positions.size(), glm::vec4(1.0f));
                mesh.colorSets[0].insert(mesh.colorSets[0].end(), p.colors.begin(), p.colors.end());
            }
            for (const uint32_t i : p.indices) mesh.indices.push_back(uint32_t(base + i));
            const size_t triangles = p.indices.size() / 3;
            const auto [part, newPart] =
                partIds.try_emplace(p.part, uint32_t(mesh.partNames.size()));
            if (newPart) mesh.partNames.push_back(p.part);
            mesh.trianglePart.insert(mesh.trianglePart.end(), triangles, part->second);
            const auto [materialSlot, newMaterial] =
                materialIds.try_emplace(p.material, uint32_t(mesh.materials.size()));
            if (newMaterial) mesh.materials.push_back(material(p.material));
            mesh.triangleMaterial.insert(mesh.triangleMaterial.end(), triangles,
                                         materialSlot->second);
        }
        if (!mAnyName) mesh.partNames.clear(), mesh.trianglePart.clear();
        MESO_TRY(validateMesh(mesh, mPath));
        return mesh;
    }

private:
    struct Primitive {
        std::vector<glm::vec3> positions, normals;
        std::vector<glm::vec4> tangents, colors;
        std::vector<std::vector<glm::vec2>> uvSets;
        std::vector<uint32_t> indices;
        std::string part;
        int material = -1;
    };

    // A texture reference's image and KHR_texture_transform; empty where it names none.
    template <class Info>
    MaterialTexture texture(const Info& info) const {
        MaterialTexture out;
        if (info.index < 0 || size_t(info.index) >= mModel.textures.size()) return out;
        const int source = mModel.textures[size_t(info.index)].source;
        if (source < 0 || size_t(source) >= mModel.images.size()) return out;
        const tinygltf::Image& image = mModel.images[size_t(source)];
        const std::string& uri = image.uri;
        if (!image.image.empty()) {
            out.path = mPath + "#image " + std::to_string(source);
            out.bytes = image.image;
        } else if (!uri.empty() && uri.rfind("data:", 0) != 0) {
            out.path = (std::filesystem::path(mPath).parent_path() / percentDecoded(uri))
                           .lexically_normal()
                           .string();
        }
        out.uvSet = std::max(0, info.texCoord);
        if (const auto it = info.extensions.find("KHR_texture_transform");
            it != info.extensions.end() && it->second.IsObject()) {
            const tinygltf::Value& t = it->second;
            const auto pair = [&](const char* key, glm::vec2& v) {
                const tinygltf::Value& a = t.Get(key);
                if (a.IsArray() && a.ArrayLen() == 2 && a.Get(0).IsNumber() && a.Get(1).IsNumber())
                    v = glm::vec2(float(a.Get(0).GetNumberAsDouble()),
                                  float(a.Get(1).GetNumberAsDouble()));
            };
            pair("offset", out.offset);
            pair("scale", out.scale);
            if (t.Get("rotation").IsNumber())
                out.rotation = float(t.Get("rotation").GetNumberAsDouble());
            if (t.Get("texCoord").IsInt())
                out.uvSet = std::max(0, t.Get("texCoord").GetNumberAsInt());
        }
        return out;
    }

    MeshMaterial material(int index) const {
        MeshMaterial out;
        if (index < 0 || size_t(index) >= mModel.materials.size()) {
            out.name = "default";
            return out;
        }
        const tinygltf::Material& m = mModel.materials[size_t(index)];
        out.name = m.name.empty() ? "material " + std::to_string(index) : m.name;
        const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
        const std::vector<double>& f = pbr.baseColorFactor;
        if (f.size() == 4)
            out.baseColorFactor = glm::vec4(float(f[0]), float(f[1]), float(f[2]), float(f[3]));
        out.baseColorTexture = texture(pbr.baseColorTexture);
        out.metallicFactor = float(pbr.metallicFactor);
        out.roughnessFactor = float(pbr.roughnessFactor);
        out.metallicRoughnessTexture = texture(pbr.metallicRoughnessTexture);
        if (m.emissiveFactor.size() == 3)
            out.emissiveFactor = glm::vec3(float(m.emissiveFactor[0]), float(m.emissiveFactor[1]),
                                           float(m.emissiveFactor[2]));
        if (const auto it = m.extensions.find("KHR_materials_emissive_strength");
            it != m.extensions.end() && it->second.Get("emissiveStrength").IsNumber())
            out.emissiveFactor *= float(it->second.Get("emissiveStrength").GetNumberAsDouble());
        out.emissiveTexture = texture(m.emissiveTexture);
        out.occlusionTexture = texture(m.occlusionTexture);
        out.occlusionStrength = float(m.occlusionTexture.strength);
        out.normalTexture = texture(m.normalTexture);
        out.normalScale = float(m.normalTexture.scale);
        out.alphaMode = m.alphaMode == "MASK"    ? AlphaMode::kMask
                        : m.alphaMode == "BLEND" ? AlphaMode::kBlend
                                                 : AlphaMode::kOpaque;
        out.alphaCutoff = float(m.alphaCutoff);
        return out;
    }

    Status addPrimitive(const tinygltf::Primitive& p, const glm::mat4& world,
                        const std::string& part) {
        const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            mode != TINYGLTF_MODE_TRIANGLE_FAN)
            return {}; // points and lines have no surface
        const auto position = p.attributes.find("POSITION");
        if (position == p.attributes.end()) return inputError(mPath, "primitive without POSITION");
        Primitive out;
        out.part = part;
        out.material = p.material;
        Result<std::vector<glm::vec3>> positions = attribute<glm::vec3>(position->second, {3}, 1);
        if (!positions) return positions.error();
        out.positions = std::move(*positions);
        const size_t n = out.positions.size();
        if (n > mVertexBudget)
            return inputError(mPath, "the nodes name more vertices than the file's size warrants");
        mVertexBudget -= n;
        const auto sameCount = [&](size_t count, const char* what) -> Status {
            if (count != n)
                return inputError(mPath, std::string(what) + " count differs from POSITION count");
            return {};
        };
        if (const auto it = p.attributes.find("NORMAL"); it != p.attributes.end()) {
            Result<std::vector<glm::vec3>> normals = attribute<glm::vec3>(it->second, {3});
            if (!normals) return normals.error();
            out.normals = std::move(*normals);
            MESO_TRY(sameCount(out.normals.size(), "NORMAL"));
        }
        if (const auto it = p.attributes.find("TANGENT"); it != p.attributes.end()) {
            Result<std::vector<glm::vec4>> tangents = attribute<glm::vec4>(it->second, {4});
            if (!tangents) return tangents.error();
            out.tangents = std::move(*tangents);
            MESO_TRY(sameCount(out.tangents.size(), "TANGENT"));
        }
        if (const auto it = p.attributes.find("COLOR_0"); it != p.attributes.end()) {
            Result<std::vector<glm::vec4>> colors = attribute<glm::vec4>(it->second, {3, 4});
            if (!colors) return colors.error();
            out.colors = std::move(*colors);
            MESO_TRY(sameCount(out.colors.size(), "COLOR_0"));
        }
        for (int s = 0;; ++s) {
            const auto it = p.attributes.find("TEXCOORD_" + std::to_string(s));
            if (it == p.attributes.end()) break;
            Result<std::vector<glm::vec2>> uvs = attribute<glm::vec2>(it->second, {2});
            if (!uvs) return uvs.error();
            MESO_TRY(sameCount(uvs->size(), "TEXCOORD"));
            for (glm::vec2& uv : *uvs) uv.y = 1.0f - uv.y; // glTF is v-down, meso v-up
            out.uvSets.push_back(std::move(*uvs));
        }
        std::vector<uint32_t> order;
        if (p.indices >= 0) {
            Result<std::vector<uint32_t>> read = indices(p.indices);
            if (!read) return read.error();
            order = std::move(*read);
            if (firstIndexOutOfRange(order, n) < order.size())
                return inputError(mPath, "vertex index out of range");
        } else {
            order.resize(n);
            for (size_t i = 0; i < n; ++i) order[i] = uint32_t(i);
        }
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            order.resize(order.size() - order.size() % 3);
            out.indices = std::move(order);
        } else {
            for (size_t k = 2; k < order.size(); ++k) {
                const bool fan = mode == TINYGLTF_MODE_TRIANGLE_FAN, odd = k % 2 == 1;
                const uint32_t a = fan ? order[0] : order[k - 2], b = order[k - 1], c = order[k];
                if (fan || !odd)
                    out.indices.insert(out.indices.end(), {a, b, c});
                else
                    out.indices.insert(out.indices.end(), {b, a, c});
            }
        }
        if (world != glm::mat4(1.0f)) {
            const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(world)));
            for (glm::vec3& v : out.positions) v = glm::vec3(world * glm::vec4(v, 1.0f));
            for (glm::vec3& v : out.normals) {
                const glm::vec3 t = normalMatrix * v;
                const float len = glm::length(t);
                v = len > 0 ? t / len : t;
            }
            for (glm::vec4& t : out.tangents) {
                const glm::vec3 d = glm::mat3(world) * glm::vec3(t);
                const float len = glm::length(d);
                t = glm::vec4(len > 0 ? d / len : d, t.w);
            }
        }
        if (!out.indices.empty()) mPrimitives.push_back(std::move(out));
        return {};
    }

    const tinygltf::Model& mModel;
    const std::string& mPath;
    std::vector<std::span<const unsigned char>> mBuffers;
    std::vector<Primitive> mPrimitives;
    std::vector<bool> mVisited;
    size_t mVertexBudget;
    bool mAnyName = false;
};

} // namespace

Result<Mesh> parseGltf(std::span<const char> bytes, const std::string& path,
                       bool allowExternalFiles) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(keepEmbeddedImage, nullptr);
    if (!allowExternalFiles) {
        tinygltf::FsCallbacks none{};
        none.FileExists = [](const std::string&, void*) { return false; };
        none.ExpandFilePath = [](const std::string& p, void*) { return p; };
        none.ReadWholeFile = [](std::vector<unsigned char>*, std::string* err, const std::string&,
                                void*) {
            if (err) *err = "external files are not read here";
            return false;
        };
        none.WriteWholeFile = [](std::string*, const std::string&,
                                 const std::vector<unsigned char>&, void*) { return false; };
        loader.SetFsCallbacks(none);
    }
    tinygltf::Model model;
    std::string error, warning;
    const std::string folder = std::filesystem::path(path).parent_path().string();
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    if (bytes.size() > 0xFFFFFFFFu) return inputError(path, "glTF file larger than 4 GiB");
    const std::optional<InPlaceGlb> inPlace =
        binary ? inPlaceGlb({data, bytes.size()}) : std::nullopt;
    if (inPlace) data = inPlace->container.data();
    const size_t size = inPlace ? inPlace->container.size() : bytes.size();
    const bool ok =
        binary ? loader.LoadBinaryFromMemory(&model, &error, &warning, data, unsigned(size), folder)
               : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(),
                                            unsigned(bytes.size()), folder);
    if (!ok) {
        std::replace(error.begin(), error.end(), '\n', ' ');
        while (!error.empty() && error.back() == ' ') error.pop_back();
        return inputError(path, "cannot read glTF" + (error.empty() ? "" : ": " + error));
    }
    // Instancing may repeat a mesh; past 16 vertices per byte of file it is a damaged file.
    GltfMeshBuilder builder(model, path, 16 * bytes.size() + (size_t(1) << 20),
                            inPlace ? inPlace->bin : std::span<const unsigned char>{});
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        const size_t scene =
            model.defaultScene >= 0 && size_t(model.defaultScene) < model.scenes.size()
                ? size_t(model.defaultScene)
                : 0;
        roots = model.scenes[scene].nodes;
    } else { // no scene: every node no other node names as a child
        std::vector<bool> child(model.nodes.size(), false);
        for (const tinygltf::Node& n : model.nodes)
            for (const int c : n.children)
                if (c >= 0 && size_t(c) < child.size()) child[size_t(c)] = true;
        for (size_t i = 0; i < child.size(); ++i)
            if (!child[i]) roots.push_back(int(i));
    }
    for (const int root : roots) MESO_TRY(builder.addNode(root, glm::mat4(1.0f)));
    return builder.finish();
}

Result<Mesh> readGltf(const std::string& path) {
    Result<MappedFile> file = MappedFile::open(path);
    if (!file) return file.error();
    return parseGltf(file->bytes(), path);
}

} // namespace meso
