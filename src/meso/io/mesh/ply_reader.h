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

// What a PLY header says, without the data: for stating a bake's memory before the file is
// read (io/mesh/mesh_size.h). `bytes` holds at least the header (it may stop anywhere after
// end_header). firstFaceOffset is where the first face's list count lies for a binary file
// whose vertices are fixed-size records and whose faces come right after them (0 otherwise).
struct PlyCounts {
    uint64_t vertices = 0, faces = 0;
    bool normals = false, uvs = false, colors = false, binary = false;
    uint64_t firstFaceOffset = 0;
};
Result<PlyCounts> parsePlyCounts(std::span<const char> bytes, const std::string& path);

} // namespace meso
