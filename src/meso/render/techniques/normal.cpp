// normal: tangent-space normal mapping as the lecture (and Cohen et al. 1998, Peercy et al.
// 1997) does it: L and V moved into the per-vertex orthonormal tangent frame in the vertex
// shader, lit against the map's normal per pixel. Needs UVs, tangents and a normal map.
#include <meso/render/techniques/techniques.h>

#include <meso/render/shader_technique.h>

namespace meso::render {

std::unique_ptr<Technique> makeNormalTechnique() {
    TechniqueInfo info;
    info.name = "normal";
    info.description = "normal mapping, L and V moved to tangent space per vertex";
    info.needs = {true, true, {MapSlot::kNormal}};
    info.shaderFiles = {"normal/normal.vert", "normal/normal.frag"};
    return std::make_unique<ShaderTechnique>(std::move(info));
}

} // namespace meso::render
