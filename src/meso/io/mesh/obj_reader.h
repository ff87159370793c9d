// meso's OBJ reader: the file is cut into chunks at line boundaries, the chunks are parsed on all
// cores, and their vertices, faces, parts and materials are merged in file order, so the Mesh is
// the same at any thread count. A meso vertex is one distinct (position, UV, normal) index
// triple in order of first use; polygons are fan-triangulated (0, i, i+1); negative indices
// count back from the last vertex read; corners without a normal get the area-weighted face
// normal sum. `o` / `g` name parts (the latest one applies), `usemtl` materials (Kd, d and map_Kd
// from the `mtllib` files, textures resolved against the MTL file's folder), and
// `v x y z r g b` vertex colours.
#pragma once

#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <functional>
#include <span>
#include <string>

namespace meso {

Result<Mesh> readObj(const std::string& path);

struct ObjParseOptions {
    bool readMaterialLibraries = true; // false: material names only, no MTL file is opened
    // The text is parsed in chunks of about this size; 0: a sixteenth of the file, at least
    // 1 MiB (chunks big enough that their arrays get huge pages, enough of them to share).
    size_t chunkBytes = 0;
    // Called once the text is no longer read, before the vertices are welded: readObj unmaps the
    // file there, so that its pages and the welding's arrays are never resident together.
    std::function<void()> textParsed;
};

// Parses OBJ text in memory; `path` names it in errors and anchors `mtllib` paths. The Mesh
// does not depend on chunkBytes or on the thread count.
Result<Mesh> parseObj(std::span<const char> text, const std::string& path,
                      const ObjParseOptions& options = {});

} // namespace meso
