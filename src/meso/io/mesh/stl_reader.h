// meso's STL reader, ascii and binary. STL has no shared vertices: each facet gives three
// vertices with the facet's normal (as every STL reader hands them on), or no normals at all
// when every facet normal is zero. Binary is told from ascii by size: a file whose length is
// exactly 84 + 50 · count is binary even if its header starts with "solid", as many exporters
// write it. An ascii loop with more than three vertices is fan-triangulated.
#pragma once

#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <span>
#include <string>

namespace meso {

Result<Mesh> readStl(const std::string& path);

// Parses STL bytes in memory; `path` names them in errors.
Result<Mesh> parseStl(std::span<const char> bytes, const std::string& path);

} // namespace meso
