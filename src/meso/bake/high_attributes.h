// What the baker's attribute maps read of the high mesh at a hit, beyond its ray scene: the
// surface's curvature, vertex colours, base colour (material factor times texture at the hit's
// UV), material and part ids, and the bounds position maps are normalized to. Built once per
// bake from the high mesh as read; bake groups map their scenes' triangles back to it.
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

struct HighAttributes {
    const Mesh* mesh = nullptr;           // the high mesh as read; outlives the bake
    std::vector<float> meanCurvature;     // per vertex (mesh/curvature.h), for curvature maps
    std::vector<Image> baseColorTextures; // per material: linear colour, or empty (factor only)
    Bounds bounds;                        // of the whole high mesh, for position maps
    std::vector<glm::vec3> partColors, materialColors; // idPaletteLinear per part / material
    // The file's vertex colours are sRGB-encoded (OBJ and PLY colours, as Blender and scanners
    // write them); glTF's COLOR_0 is linear by its specification.
    bool srgbVertexColors = false;

    // Each at a hit on triangle `triangle` of `mesh` (not a group scene's index) with
    // barycentrics w. Linear RGB unless said otherwise.
    float curvatureAt(uint32_t triangle, glm::vec3 w) const;
    glm::vec3 vertexColorAt(uint32_t triangle, glm::vec3 w) const; // first colour set
    glm::vec3 baseColorAt(uint32_t triangle, glm::vec3 w) const;
    glm::vec3 partColorOf(uint32_t triangle) const;     // idPaletteLinear of its part
    glm::vec3 materialColorOf(uint32_t triangle) const; // idPaletteLinear of its material
    uint32_t partOf(uint32_t triangle) const;
    uint32_t materialOf(uint32_t triangle) const;
};

// `textures`: per material of `high`, its base-colour texture decoded to linear (or empty).
// Curvature is computed only when `withCurvature` is set.
HighAttributes makeHighAttributes(const Mesh& high, std::vector<Image> textures,
                                  bool withCurvature);

} // namespace meso
