// The Technique interface: one way of shading the scene (gouraud, phong, normal, ...). Each
// technique is a small unit, one C++ file in render/techniques/ plus its shader files under
// shaders/<technique>/, listed once in technique_registry.cpp. Techniques draw into whatever
// framebuffer is bound, with the FrameBlock, MaterialBlock and TechniqueBlock uniform buffers
// and the four map textures already bound at the points of bindings.h (SceneRenderer does it).
//
// A technique's life: checkInput (the user's parameters and material, before any file is read
// or any GL work), compile (its programs, on a current context), prepare (the scene's CPU-side
// data: the mesh and the maps as images, from which it builds what it derives, such as maximum
// mipmaps or filtered normal chains; again whenever the scene changes), then draw per frame.
// No technique reads a texture back from the GPU.
//
// To add one: write render/techniques/<name>.cpp with a factory returning a Technique (most
// are a ShaderTechnique: info + stage files), its shaders, and one row in the registry table.
#pragma once

#include <meso/core/result.h>
#include <meso/render/bindings.h>
#include <meso/render/gl_context.h>
#include <meso/render/scene.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace meso::render {

class GpuMesh;

// A number the user can set (--param name=value, the viewer's sliders). Its slot is its index
// in TechniqueInfo::parameters: the value lands in TechniqueBlock::values[slot / 4][slot % 4],
// and GLSL reads it as techniqueParameter(MESO_PARAM_<NAME>) (parameterDefines).
struct TechniqueParameter {
    std::string name;        // lower case with hyphens: "seam-width"
    std::string description; // one line, with its unit
    float defaultValue = 0;
    float minValue = 0; // slider range and accepted range
    float maxValue = 1;
};

inline constexpr int kMaxTechniqueParameters = 16; // the floats of TechniqueBlock

struct TechniqueInfo {
    std::string name;
    std::string description; // one line for --help and the viewer
    SceneNeeds needs;
    std::vector<TechniqueParameter> parameters; // at most kMaxTechniqueParameters
    GlProfile profile = GlProfile::kCore45;
    std::vector<std::string> shaderFiles; // every file under shaders/ it loads (GLSL or ARB)
};

// "#define MESO_PARAM_<NAME> <slot>\n" for each of `info`'s parameters, NAME upper case with
// '_' for '-' ("max-steps" → MESO_PARAM_MAX_STEPS): the one place GLSL learns a slot.
std::string parameterDefines(const TechniqueInfo& info);

// The slot of the parameter `name`, or -1.
int parameterSlot(const TechniqueInfo& info, const std::string& name);

// Where a parameter's value lives in a TechniqueBlock.
inline float& parameterValue(TechniqueBlock& block, int slot) {
    return block.values[slot / 4][slot % 4];
}

// The CPU side of the scene a technique draws, as prepare() sees it. Every map is given: one
// that is absent or switched off is the 1×1 default image (texture.h), the texture the
// renderer binds in its place.
struct TechniqueScene {
    const Mesh* mesh = nullptr;
    std::string meshPath;       // for messages
    bool meshHasNormals = true; // false: the file had none (loadScene computed them)
    const Image* maps[kMapSlotCount] = {};
    const Image& map(MapSlot slot) const { return *maps[int(slot)]; }
};

// The TechniqueScene of a loaded scene with the maps `enabled` (nullptr: all) switched on.
TechniqueScene techniqueScene(const LoadedScene& scene, const bool* enabled = nullptr);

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
    // Checks what the user asked for before anything is loaded: may clamp `parameters` in place
    // (one line in `warnings` each) and reject a material it cannot draw (kUsage). `meso render`
    // and `meso view` both call it. Default: nothing to check.
    virtual Status checkInput(std::map<std::string, float>& parameters, const Material& material,
                              std::vector<std::string>& warnings) const;
    // Compiles the technique's programs on the current context. Errors name the shader file
    // and line; a missing extension is ErrorKind::kMissingFeature.
    virtual Status compile() = 0;
    // Builds what the technique derives from the scene (after compile(), on the same context).
    // Errors: input the technique cannot draw (kInput, naming the file). Default: nothing.
    virtual Status prepare(const TechniqueScene& scene);
    // Draws the mesh (compile() and prepare() succeeded on this context).
    virtual void draw(const DrawContext& context) = 0;
    // Lines about what prepare() built (sizes, counts), for `meso render --stats` and the
    // viewer. Default: none.
    virtual std::vector<std::string> report() const { return {}; }
};

// The TechniqueBlock of `info`'s parameters: the given values by name, defaults elsewhere.
// Errors (kUsage): an unknown parameter name (listing the known ones), a value out of range.
Result<TechniqueBlock> techniqueValues(const TechniqueInfo& info,
                                       const std::map<std::string, float>& given);

} // namespace meso::render
