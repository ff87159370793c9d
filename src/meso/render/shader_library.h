// GLSL files by name: the shaders under shaders/ are embedded into the binary at build time
// (shaders/embed_shaders.cmake), so `meso` runs from any directory. One include mechanism:
// a line `#include "lib/common.glsl"` (name relative to shaders/) is replaced by that file,
// once per stage (later includes of the same file are skipped, like #pragma once). Each file
// gets a GLSL source-string number, and `#line` directives keep the driver's line numbers
// true, so compile errors are reported as "shaders/phong/phong.frag:12: ...".
#pragma once

#include <meso/core/result.h>

#include <string>
#include <string_view>
#include <vector>

namespace meso::render {

// The names of every embedded shader file ("lib/common.glsl", "phong/phong.vert", ...).
std::vector<std::string> shaderNames();

// The text of one embedded file, or an input error naming it.
Result<std::string_view> shaderText(std::string_view name);

// A stage's source with its includes resolved. files[i] is the name behind GLSL source-string
// number i (files[0] is the stage file itself).
struct ExpandedShader {
    std::string text;
    std::vector<std::string> files;
};

// Resolves includes of the stage file `name`. With `preamble` non-empty, it is placed right
// after the #version line (the first line of every stage file). Errors: unknown file, an
// include cycle, an #include line that does not name a file in quotes.
Result<ExpandedShader> expandShader(std::string_view name, const std::string& preamble);

// The same for a stage given as text under the name `name` (not embedded).
Result<ExpandedShader> expandShaderText(std::string_view name, std::string_view text,
                                        const std::string& preamble);

// Rewrites a driver's info log so that "0:12(3): error" (Mesa), "0(12) : error" (NVIDIA) and
// "ERROR: 0:12:" (glslang) read "shaders/<file>:12: error". Lines without a location stay.
std::string mapShaderLog(std::string_view log, const std::vector<std::string>& files);

} // namespace meso::render
