// The Technique interface: one way of shading the scene (gouraud, phong, normal, ...). Each
// technique is a small unit, one C++ file in render/techniques/ plus its shader files under
// shaders/<technique>/, listed once in technique_registry.cpp. Techniques draw into whatever
// framebuffer is bound, with the FrameBlock, MaterialBlock and TechniqueBlock uniform buffers
// and the four map textures already bound at the points of bindings.h (SceneRenderer does it).
//
// To add one: write render/techniques/<name>.cpp with a factory returning a Technique (most
// are a ShaderTechnique: info + stage files), its shaders, and one row in the registry table.
#pragma once

#include <meso/core/result.h>
#include <meso/render/bindings.h>
#include <meso/render/gl_context.h>
#include <meso/render/scene.h>

#include <memory>
#include <string>
#include <vector>

namespace meso::render {

class GpuMesh;

// A number the user can set (--param name=value, the viewer's sliders). Its value lands in
// TechniqueBlock::values[slot / 4][slot % 4].
struct TechniqueParameter {
    std::string name;        // lower case with hyphens: "seam-width"
    std::string description; // one line, with its unit
    float defaultValue = 0;
    float minValue = 0; // slider range and accepted range
    float maxValue = 1;
    int slot = 0; // 0 .. 15
};

struct TechniqueInfo {
    std::string name;
    std::string description; // one line for --help and the viewer
    SceneNeeds needs;
    std::vector<TechniqueParameter> parameters;
    GlProfile profile = GlProfile::kCore45;
    std::vector<std::string> shaderFiles; // every file under shaders/ it loads (GLSL or ARB)
};

// What a technique's draw() gets. The blocks are also bound as uniform buffers; the CPU copies
// are for techniques that cannot read uniform buffers (arb-legacy).
struct DrawContext {
    const GpuMesh& gpuMesh;
    const Mesh& mesh;
    const FrameBlock& frame;
    const MaterialBlock& material;
    const TechniqueBlock& values;
};

class Technique {
public:
    virtual ~Technique() = default;
    virtual const TechniqueInfo& info() const = 0;
    // Compiles the technique's programs on the current context. Errors name the shader file
    // and line; a missing extension is ExitCode::kMissingFeature.
    virtual Status prepare() = 0;
    // Draws the mesh (prepare() succeeded on this context).
    virtual void draw(const DrawContext& context) = 0;
};

// The TechniqueBlock of `info`'s parameters: the given values by name, defaults elsewhere.
// Errors (kUsage): an unknown parameter name (listing the known ones), a value out of range.
Result<TechniqueBlock> techniqueValues(const TechniqueInfo& info,
                                       const std::map<std::string, float>& given);

} // namespace meso::render
