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

// A surface material as the file names it: what the baker's material and colour maps need.
struct MeshMaterial {
    std::string name;
    glm::vec4 baseColorFactor{1.0f}; // linear RGBA: OBJ Kd (and d), glTF baseColorFactor
    std::string baseColorTexture;    // OBJ map_Kd, glTF baseColorTexture; a path resolved
                                     // against the mesh file's folder, or empty
    // A texture the file embeds (a GLB buffer view, a data: URI): its encoded bytes (PNG or
    // JPEG), with baseColorTexture naming it as "<mesh file>#image <n>" for messages.
    std::vector<uint8_t> baseColorTextureBytes;
};

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;             // empty, or one per vertex
    std::vector<std::vector<glm::vec2>> uvSets; // each one per vertex
    std::vector<glm::vec4> tangents;            // empty, or one per vertex
    std::vector<uint32_t> indices;              // three per triangle, counter-clockwise front

    // What the file says beyond geometry. Each is empty when the file has none. The baker reads
    // them (bake groups match parts by name; the part-id, material-id, base-color and
    // vertex-color maps), withTangents carries them over, the glTF writer writes none of them.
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
