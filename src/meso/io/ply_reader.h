// meso's PLY reader: ascii and binary (both byte orders). Vertex properties x y z, nx ny nz,
// u v / s t / texture_u texture_v / texture_s texture_t, red green blue [alpha] (integer
// colours scaled to [0, 1]); faces as lists of any size (vertex_indices or vertex_index),
// fan-triangulated (0, i, i+1); other elements and properties are skipped. Vertex order and
// indices are the file's. Every count is checked against the bytes the file has left before
// anything is allocated, so no header can make meso allocate or loop beyond the file's size.
#pragma once

#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <span>
#include <string>

namespace meso {

Result<Mesh> readPly(const std::string& path);

// Parses PLY bytes in memory; `path` names them in errors.
Result<Mesh> parsePly(std::span<const char> bytes, const std::string& path);

} // namespace meso
