// Mesh: meso's indexed triangle mesh. One index buffer addresses every attribute; a vertex is
// one distinct combination of the file's attribute indices, in order of first use, so the
// file's triangulation and vertex order are kept.
//
// Conventions: right-handed object space in mesh units. UVs have their origin at the image's
// bottom-left (v up, as OBJ and OpenGL; glTF's v-down UVs are flipped on import and export),
// so texel (x, y) of an image whose row 0 is the top row has its centre at
// uv = ((x + 0.5) / W, 1 - (y + 0.5) / H). Tangents are MikkTSpace/glTF style: xyz the tangent,
// w = ±1 the handedness, bitangent = w · cross(N, T).
#pragma once

#include <meso/core/result.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace meso {

// A texture a material names: a file, or an image the mesh file embeds.
struct MaterialTexture {
    std::string path; // resolved against the mesh file's folder; "<mesh file>#image <n>" when
                      // embedded (for messages), empty when there is none
    std::vector<uint8_t> bytes; // an embedded texture's encoded bytes (PNG or JPEG), else empty
    int uvSet = 0;              // glTF texCoord
    // KHR_texture_transform (glTF's v-down UVs): uv' = offset + R(rotation) · (scale ∘ uv).
    glm::vec2 offset{0.0f}, scale{1.0f};
    float rotation = 0; // radians, counter-clockwise in the image
    bool empty() const { return path.empty(); }
    bool transformed() const {
        return offset != glm::vec2(0.0f) || scale != glm::vec2(1.0f) || rotation != 0;
    }
};

enum class AlphaMode { kOpaque, kMask, kBlend }; // glTF's alphaMode

// A surface material as the file names it: what the baker's material and colour maps need, in
// glTF's metallic-roughness terms. Factors multiply textures; a map whose texture is missing
// takes its factor.
struct MeshMaterial {
    std::string name;
    glm::vec4 baseColorFactor{1.0f};  // linear RGBA: OBJ Kd (and d), glTF baseColorFactor
    MaterialTexture baseColorTexture; // sRGB colour, alpha = opacity: OBJ map_Kd, glTF's
    float metallicFactor = 1;         // glTF's default 1; OBJ Pm (0 without it)
    float roughnessFactor = 1;        // glTF's default 1; OBJ Pr, else from Ns as Blender does
    MaterialTexture metallicRoughnessTexture;          // glTF: roughness in G, metallic in B
    MaterialTexture metallicTexture, roughnessTexture; // OBJ map_Pm / map_Pr, FBX: channel R
    glm::vec3 emissiveFactor{0.0f};   // linear, times KHR_materials_emissive_strength; OBJ Ke
    MaterialTexture emissiveTexture;  // sRGB: glTF emissiveTexture, OBJ map_Ke
    MaterialTexture opacityTexture;   // OBJ map_d (channel R, or alpha where it has one); glTF
                                      // takes opacity from the base colour's alpha
    MaterialTexture occlusionTexture; // glTF occlusionTexture (channel R); FBX ambient occlusion
    float occlusionStrength = 1;      // occlusion = 1 + strength · (texture - 1)
    MaterialTexture normalTexture;    // tangent space, +Y green (glTF's; OBJ norm / map_Bump)
    float normalScale = 1;            // scales the texture's X and Y (glTF normalTexture.scale)
    AlphaMode alphaMode = AlphaMode::kOpaque;
    float alphaCutoff = 0.5f; // of kMask
};

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;             // empty, or one per vertex
    std::vector<std::vector<glm::vec2>> uvSets; // each one per vertex
    std::vector<glm::vec4> tangents;            // empty, or one per vertex
    std::vector<uint32_t> indices;              // three per triangle, counter-clockwise front

    // What the file says beyond geometry. Each is empty when the file has none. The baker reads
    // them (bake groups match parts by name; the id, colour and material-channel
    // maps), withTangents carries them over, the glTF writer writes none of them.
    std::vector<std::string> partNames;     // OBJ o / g, glTF node or mesh names; first use order
    std::vector<uint32_t> trianglePart;     // empty, or per triangle an index into partNames
    std::vector<MeshMaterial> materials;    // in order of first use
    std::vector<uint32_t> triangleMaterial; // empty, or per triangle an index into materials
    // Vertex colours, each set RGBA per vertex as the file holds them (OBJ v x y z r g b, PLY
    // red green blue [alpha] scaled to [0, 1], glTF COLOR_0); alpha 1 where the file has none.
    std::vector<std::vector<glm::vec4>> colorSets;

    size_t vertexCount() const { return positions.size(); }
    size_t triangleCount() const { return indices.size() / 3; }
    bool hasNormals() const { return !normals.empty(); }
    bool hasUvs() const { return !uvSets.empty(); }
    bool hasTangents() const { return !tangents.empty(); }
    bool hasParts() const { return !partNames.empty(); }
    bool hasMaterials() const { return !materials.empty(); }

    // Corner c (0 .. 3·triangles) names vertex indices[c].
    glm::vec3 cornerPosition(size_t corner) const { return positions[indices[corner]]; }
};

// Axis-aligned bounds of the positions; min > max for an empty mesh.
struct Bounds {
    glm::vec3 min{1e30f};
    glm::vec3 max{-1e30f};
    glm::vec3 extent() const { return max - min; }
};
Bounds computeBounds(const Mesh& mesh);

// Checks what readers must reject: no triangles, an index count not divisible by 3, indices out
// of range, attribute arrays of the wrong length, NaN or infinite positions, normals or UVs,
// part or material lists whose length or indices do not fit.
// `path` names the file in the error.
Status validateMesh(const Mesh& mesh, const std::string& path);

// The first i with indices[i] >= vertexCount, or indices.size() where there is none (in
// parallel; the same answer at any thread count).
size_t firstIndexOutOfRange(const std::vector<uint32_t>& indices, size_t vertexCount);
// The first element with a NaN or infinite component, or values.size() where there is none.
size_t firstNonFinite(const std::vector<glm::vec3>& values);

// Area-weighted vertex normals (for meshes that come without normals): each vertex's sum of
// its triangles' cross products, in triangle order, normalized; (0, 0, 1) where the sum is zero.
// On all cores, bit-identical to the serial loop at any thread count.
std::vector<glm::vec3> computeVertexNormals(const Mesh& mesh);

} // namespace meso
