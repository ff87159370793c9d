// How big a mesh file's mesh will be, from its header alone: what a bake states about its
// memory before it reads anything (jobs/bake_memory.h). Reads at most about a megabyte.
//
// PLY: the header's vertex and face counts (triangles from the first face's side count); GLB
// and glTF: the JSON's accessor counts of every mesh primitive; binary STL: its triangle count;
// OBJ: sixteen 64 KiB windows spread over the file, their v / vt / vn lines and face corners
// scaled to the file's size; any other format (read through Assimp): its size at 30 bytes a
// triangle. `exact` says whether the counts are the file's own.
#pragma once

#include <meso/core/result.h>

#include <cstdint>
#include <string>

namespace meso {

struct MeshSize {
    uint64_t vertices = 0;  // meso vertices (distinct attribute combinations), about
    uint64_t triangles = 0; // after fan triangulation
    uint64_t fileBytes = 0;
    bool normals = false, uvs = false, colors = false;
    bool exact = false;
};

// Errors: the file cannot be opened, or its header is not of its kind (an input error naming
// the file, as the reader would give).
Result<MeshSize> peekMeshSize(const std::string& path);

} // namespace meso
