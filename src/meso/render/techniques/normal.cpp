// normal: normal mapping with the TBN applied per pixel, the MikkTSpace decoding rule
// (Mikkelsen 2008: unnormalized interpolated N and T, B = w cross(N, T)), lit in world space.
// The decode meso's baker targets, and what glTF viewers do. (Called normal-world before.)
#include <meso/render/techniques/techniques.h>

#include <meso/render/shader_technique.h>

namespace meso::render {

std::unique_ptr<Technique> makeNormalTechnique() {
    TechniqueInfo info;
    info.name = "normal";
    info.description =
        "normal mapping, MikkTSpace-exact: the map's normal to world space per pixel";
    info.needs = {true, true, {MapSlot::kNormal}};
    info.shaderFiles = {"normal/normal.vert", "normal/normal.frag"};
    return std::make_unique<ShaderTechnique>(std::move(info));
}

} // namespace meso::render
