// OBJ material libraries (.mtl), read into glTF's metallic-roughness terms (mesh.h), the way
// Blender's OBJ importer reads them: Kd and map_Kd the base colour, d (or Tr = 1 - d) and map_d
// its opacity, Pm / map_Pm metallic (0 without them), Pr / map_Pr roughness (without them
// 1 - sqrt(Ns / 1000), the inverse of Blender's export), Ke / map_Ke emission, norm (or map_Bump
// / bump, which Blender writes normal maps as) the normal texture with -bm its scale. A
// texture's -o and -s options give its offset and scale. Paths resolve against the MTL file's
// folder. Other statements are ignored; a material named twice keeps its last definition.
#pragma once

#include <meso/mesh/mesh.h>

#include <span>
#include <string>
#include <vector>

namespace meso {

// Never fails: an unreadable statement leaves the material's defaults (factor 1, no texture).
std::vector<MeshMaterial> parseMtl(std::span<const char> text, const std::string& folder);

} // namespace meso
