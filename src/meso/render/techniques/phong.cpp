// phong: per-pixel Blinn-Phong (Phong 1975 interpolation; Blinn 1977 half vector). The vertex
// shader moves the normal, the light vector L and the view vector V into camera space; the
// rasterizer interpolates them; the fragment shader normalizes and lights.
#include <meso/render/techniques/techniques.h>

#include <meso/render/shader_technique.h>

namespace meso::render {

std::unique_ptr<Technique> makePhongTechnique() {
    TechniqueInfo info;
    info.name = "phong";
    info.description = "per-pixel Blinn-Phong: N, L, V interpolated in camera space";
    info.shaderFiles = {"phong/phong.vert", "phong/phong.frag"};
    return std::make_unique<ShaderTechnique>(std::move(info));
}

} // namespace meso::render
