// bump (Blinn 1978, "Simulation of wrinkled surfaces"): the height map's UV derivatives
// perturb the interpolated normal along the unit tangent frame, N' = N + B_s T + B_t B.
// Needs UVs, tangents and a height map; the strength is the material's height scale.
#include <meso/render/techniques/techniques.h>

#include <meso/render/shader_technique.h>

namespace meso::render {

std::unique_ptr<Technique> makeBumpTechnique() {
    TechniqueInfo info;
    info.name = "bump";
    info.description = "bump mapping: height-map derivatives perturb N along T and B";
    info.needs = {true, true, {MapSlot::kHeight}};
    info.shaderFiles = {"bump/bump.vert", "bump/bump.frag"};
    return std::make_unique<ShaderTechnique>(std::move(info));
}

} // namespace meso::render
