// normal-world: normal mapping with the TBN applied per pixel (the MikkTSpace decoding rule,
// Mikkelsen 2008: unnormalized interpolated N and T, B = w cross(N, T)), lit in world space.
// What glTF viewers do; the reference `normal` is compared against.
#include <meso/render/techniques/techniques.h>

#include <meso/render/shader_technique.h>

namespace meso::render {

std::unique_ptr<Technique> makeNormalWorldTechnique() {
    TechniqueInfo info;
    info.name = "normal-world";
    info.description = "normal mapping, the map's normal to world space per pixel (MikkTSpace)";
    info.needs = {true, true, {MapSlot::kNormal}};
    info.shaderFiles = {"normal_world/normal_world.vert", "normal_world/normal_world.frag"};
    return std::make_unique<ShaderTechnique>(std::move(info));
}

} // namespace meso::render
