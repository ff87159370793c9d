#include <meso/render/shader_technique.h>

#include <meso/render/gpu_mesh.h>

namespace meso::render {

ShaderTechnique::ShaderTechnique(TechniqueInfo info) : mInfo(std::move(info)) {}

Status ShaderTechnique::compile() {
    Result<GlProgram> program = buildProgram(mInfo.shaderFiles, parameterDefines(mInfo));
    if (!program) return program.error();
    mProgram = std::move(*program);
    return {};
}

void ShaderTechnique::draw(const DrawContext& context) {
    mProgram.use();
    context.gpuMesh.draw();
}

} // namespace meso::render
