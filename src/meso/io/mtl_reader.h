// OBJ material libraries (.mtl): the base colour of each material, as the baker needs it.
// Kd gives the RGB factor, d (or Tr = 1 - d) its alpha, map_Kd the texture, resolved against
// the MTL file's folder. Other statements are ignored; a material named twice keeps its last
// definition.
#pragma once

#include <meso/mesh/mesh.h>

#include <span>
#include <string>
#include <vector>

namespace meso {

// Never fails: an unreadable statement leaves the material's defaults (factor 1, no texture).
std::vector<MeshMaterial> parseMtl(std::span<const char> text, const std::string& folder);

} // namespace meso
