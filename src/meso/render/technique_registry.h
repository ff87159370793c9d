// Every technique by name. The table in technique_registry.cpp is the one list: `meso render
// --technique`, `meso view`'s menu, the benchmarks and the shader tests all read it.
#pragma once

#include <meso/core/result.h>
#include <meso/render/technique.h>

#include <memory>
#include <string>
#include <vector>

namespace meso::render {

// Names in table order.
std::vector<std::string> techniqueNames();

// A new, unprepared technique. Error (kUsage): unknown name, with the nearest known name.
Result<std::unique_ptr<Technique>> createTechnique(const std::string& name);

} // namespace meso::render
