// Debug views: the shading normal (normal map applied when given), the tangent with its
// handedness, and the UV layout with a checker. Each writes exact values to the image file
// (see shaders/debug/*.frag).
#include <meso/render/techniques/techniques.h>

#include <meso/render/shader_technique.h>

namespace meso::render {

std::unique_ptr<Technique> makeDebugNormalsTechnique() {
    TechniqueInfo info;
    info.name = "debug-normals";
    info.description = "debug: world-space shading normal as n/2 + 1/2 (normal map applied)";
    info.needs = {true, true, {}};
    info.shaderFiles = {"debug/debug.vert", "debug/normals.frag"};
    return std::make_unique<ShaderTechnique>(std::move(info));
}

std::unique_ptr<Technique> makeDebugTangentsTechnique() {
    TechniqueInfo info;
    info.name = "debug-tangents";
    info.description = "debug: world-space tangent as t/2 + 1/2, inverted where w < 0";
    info.needs = {true, true, {}};
    info.shaderFiles = {"debug/debug.vert", "debug/tangents.frag"};
    return std::make_unique<ShaderTechnique>(std::move(info));
}

std::unique_ptr<Technique> makeDebugUvTechnique() {
    TechniqueInfo info;
    info.name = "debug-uv";
    info.description = "debug: fract(u), fract(v) as red, green, with a checker in blue";
    info.needs = {true, false, {}};
    info.parameters = {{"checker-cells", "checker cells per UV unit", 8, 1, 1024}};
    info.shaderFiles = {"debug/debug.vert", "debug/uv.frag"};
    return std::make_unique<ShaderTechnique>(std::move(info));
}

} // namespace meso::render
