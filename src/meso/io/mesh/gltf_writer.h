// glTF 2.0 out through tinygltf: positions, normals, one UV set (TEXCOORD_0, flipped to glTF's
// v-down convention), TANGENT, indices, and a metallic-roughness material whose textures are the
// maps a bake made: base colour, metallic-roughness, normal, occlusion, emissive, with the
// alpha mode and cut-off. .gltf writes the buffer embedded as a data URI and references each
// texture by relative path; .glb embeds buffer and images. A file used by several slots (an
// ORM texture for occlusion and metallic-roughness) is one image. Every file passes the Khronos
// glTF validator (tested).
#pragma once

#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <glm/glm.hpp>

#include <map>
#include <string>

namespace meso {

enum class GltfAlphaMode { kOpaque, kMask, kBlend };

// glTF's metallic-roughness material. Each texture is a PNG or JPEG path (empty: none); factors
// multiply the textures as glTF says (a slot without a texture is its factor alone).
struct GltfMaterial {
    std::string name = "meso";
    std::string baseColorTexture; // sRGB colour, alpha in A where it has one
    glm::vec4 baseColorFactor{1.0f};
    std::string metallicRoughnessTexture; // linear: roughness in G, metallic in B
    float metallicFactor = 0.0f;          // 0: a dielectric unless a texture says otherwise
    float roughnessFactor = 0.5f;
    std::string normalTexture;      // tangent-space, +Y (OpenGL) green, MikkTSpace frame
    std::string occlusionTexture;   // linear, occlusion in R
    std::string emissiveTexture;    // sRGB
    glm::vec3 emissiveFactor{0.0f}; // 1 where an emissive texture is given
    GltfAlphaMode alphaMode = GltfAlphaMode::kOpaque;
    float alphaCutoff = 0.5f; // kMask only
    bool doubleSided = false;
};

struct GltfWriteOptions {
    GltfMaterial material;
    int uvSet = 0; // which of the mesh's UV sets becomes TEXCOORD_0
    // Where a texture's bytes are now, for a .glb to embed, when they are not yet at the path the
    // material names (outputs staged under temporary names until a bake commits them).
    std::map<std::string, std::string> stagedTextures;
};

// Writes atomically. Normals and tangents are written only if the mesh has them; glTF requires
// unit normals and unit xyz tangents with w = ±1, so they are normalized on the way out. An
// output error for a texture that is not .png / .jpg / .jpeg (the image types of core glTF);
// an input error for one a .glb cannot read to embed.
Status writeGltf(const std::string& path, const Mesh& mesh, const GltfWriteOptions& options = {});

} // namespace meso
