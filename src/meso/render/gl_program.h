// A linked GLSL program built from embedded shader files (shader_library.h). The stage comes
// from the extension: .vert .tesc .tese .geom .frag .comp. Every stage gets glslPreamble()
// (bindings.h) after its #version line.
#pragma once

#include <meso/core/result.h>

#include <string>
#include <vector>

namespace meso::render {

// Owns one GL program object; move-only. Needs a current context to create and destroy.
class GlProgram {
public:
    GlProgram() = default;
    explicit GlProgram(unsigned id) : mId(id) {}
    ~GlProgram();
    GlProgram(GlProgram&& other) noexcept : mId(other.mId) { other.mId = 0; }
    GlProgram& operator=(GlProgram&& other) noexcept;
    GlProgram(const GlProgram&) = delete;
    GlProgram& operator=(const GlProgram&) = delete;

    unsigned id() const { return mId; }
    void use() const;

private:
    unsigned mId = 0;
};

// Compiles and links `stageFiles` (names relative to shaders/). A compile error names the file
// and line inside shaders/ where the driver found it ("GLSL compile error: ...
// 'shaders/phong/phong.frag' (line 12)"); a link error names the first stage file.
// `defines` (whole #define lines) follow glslPreamble() in every stage: a technique's
// parameter slots (technique.h, parameterDefines).
Result<GlProgram> buildProgram(const std::vector<std::string>& stageFiles,
                               const std::string& defines = "");

// The same from sources given as (name, text) pairs, whose includes resolve against the
// embedded library (tests compile sources that are not embedded).
Result<GlProgram>
buildProgramFromSources(const std::vector<std::pair<std::string, std::string>>& stages,
                        const std::string& defines = "");

// The GL stage enum for a file name's extension, or 0 if it names no GLSL stage.
unsigned stageForFile(const std::string& name);

} // namespace meso::render
