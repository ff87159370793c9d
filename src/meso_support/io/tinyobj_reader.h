// The OBJ path meso had before its own reader: tinyobjloader, one thread. Kept outside the
// library as the reference the parallel reader is tested against (the same Mesh) and measured
// against (bench/mesh_load.cpp); meso itself reads OBJ with io/mesh/obj_reader.h.
#pragma once

#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <string>

namespace meso {

// The same Mesh as readObj (io/mesh/obj_reader.h) gives for the files both accept; input errors
// name the file. Refuses coordinates tinyobjloader would read as 0 ("nan", "1.#INF").
Result<Mesh> readObjTinyObj(const std::string& path);

} // namespace meso
