// The common case of a Technique: one GLSL program (a list of stage files under shaders/)
// drawing the mesh's triangles once.
#pragma once

#include <meso/render/gl_program.h>
#include <meso/render/technique.h>

namespace meso::render {

class ShaderTechnique : public Technique {
public:
    // info.shaderFiles are the stage files, linked into one program.
    explicit ShaderTechnique(TechniqueInfo info);

    const TechniqueInfo& info() const override { return mInfo; }
    Status compile() override; // with parameterDefines(info)
    void draw(const DrawContext& context) override;

    const GlProgram& program() const { return mProgram; }

private:
    TechniqueInfo mInfo;
    GlProgram mProgram;
};

} // namespace meso::render
