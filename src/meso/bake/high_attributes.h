// What the baker's attribute maps read of the high mesh at a hit, beyond its ray scene: the
// surface's curvature, vertex colours, its material's channels (factors times textures at the
// hit's UV: base colour, opacity, roughness, metallic, emission, occlusion) and normal texture,
// material and part ids, and the bounds position maps are normalized to. Built once per bake
// from the high mesh as read; bake groups map their scenes' triangles back to it.
#pragma once

#include <meso/bake/ray_scene.h>
#include <meso/core/image.h>
#include <meso/mesh/mesh.h>

#include <string_view>
#include <vector>

namespace meso {

// The id maps' palette: a colour per name, the same in every bake (FNV-1a of the name picks a
// hue; saturation and value vary a little with more of its bits, so neighbouring hues still
// differ). sRGB-encoded values in [0, 1], each a multiple of 1/255, so 8-bit files hold them
// exactly.
glm::vec3 idPaletteColor(std::string_view name);
// The same colour, linear: what id maps hold before they are written sRGB-encoded.
glm::vec3 idPaletteLinear(std::string_view name);

// A material's textures, decoded (each empty where it has none, or it could not be read):
// colour ones (base colour, emission) to linear RGB, alpha as stored; data ones as stored.
struct MaterialImages {
    Image baseColor, metallicRoughness, metallic, roughness, emissive, opacity, occlusion, normal;
};

// The channels of MaterialSample, as flags to ask for some of them.
enum MaterialChannel : unsigned {
    kChannelBaseColor = 1u << 0,
    kChannelOpacity = 1u << 1,
    kChannelRoughness = 1u << 2,
    kChannelMetallic = 1u << 3,
    kChannelEmissive = 1u << 4,
    kChannelOcclusion = 1u << 5,
};

// A material at a hit: factor times texture, linear; only the channels asked are set.
struct MaterialSample {
    glm::vec3 baseColor{1.0f}, emissive{0.0f};
    float opacity = 1, roughness = 1, metallic = 0, occlusion = 1;
};

struct HighAttributes {
    const Mesh* mesh = nullptr;                 // the high mesh as read; outlives the bake
    std::vector<float> meanCurvature;           // per vertex (mesh/curvature.h), for curvature maps
    std::vector<MaterialImages> materialImages; // per material
    // Per corner of `mesh`, MikkTSpace tangents (xyz, sign in w) where a material has a normal
    // texture (makeHighAttributes' withNormalFrames), else empty.
    std::vector<glm::vec4> cornerTangents;
    Bounds bounds;                                     // of the whole high mesh, for position maps
    std::vector<glm::vec3> partColors, materialColors; // idPaletteLinear per part / material
    // The file's vertex colours are sRGB-encoded (OBJ and PLY colours, as Blender and scanners
    // write them); glTF's COLOR_0 is linear by its specification.
    bool srgbVertexColors = false;
    // glTF's COLOR_0 multiplies the base colour and its alpha (the glTF 2.0 specification,
    // 3.9.2); OBJ and PLY colours are vertex data beside the material.
    bool vertexColorsTintBaseColor = false;

    // Each at a hit on triangle `triangle` of `mesh` (not a group scene's index) with
    // barycentrics w. Linear RGB unless said otherwise.
    float curvatureAt(uint32_t triangle, glm::vec3 w) const;
    glm::vec3 vertexColorAt(uint32_t triangle, glm::vec3 w) const; // first colour set
    glm::vec3 baseColorAt(uint32_t triangle, glm::vec3 w) const;
    // The material channels `channels` (MaterialChannel flags) at a hit.
    MaterialSample materialAt(uint32_t triangle, glm::vec3 w, unsigned channels) const;
    // True where some material's normal texture is loaded with the frames it needs.
    bool hasNormalTextures() const { return !cornerTangents.empty(); }
    // `normal` (the hit's interpolated vertex normal, any length) with the triangle's material
    // normal texture applied in the high's MikkTSpace frame: T the interpolated corner tangent,
    // B = sign · N × T, n = normalize(x·T + y·B + z·N) of the texel's (x·scale, y·scale, z),
    // +Y green. `normal` itself where the material has no normal texture.
    glm::vec3 texturedNormal(uint32_t triangle, glm::vec3 w, glm::vec3 normal) const;
    glm::vec3 partColorOf(uint32_t triangle) const;     // idPaletteLinear of its part
    glm::vec3 materialColorOf(uint32_t triangle) const; // idPaletteLinear of its material
    uint32_t partOf(uint32_t triangle) const;
    uint32_t materialOf(uint32_t triangle) const;
};

// `images`: per material of `high`, its decoded textures (missing entries: none). Curvature is
// computed only when `withCurvature` is set; the tangent frames of normal textures only when
// `withNormalFrames` is and some material has a normal image (MikkTSpace from UV set 0 and
// the mesh's normals, or its area-weighted ones where it has none, as the ray scene's).
HighAttributes makeHighAttributes(const Mesh& high, std::vector<MaterialImages> images,
                                  bool withCurvature, bool withNormalFrames = false);

} // namespace meso
