// A Mesh as a flat byte stream, so that meso's reader process (isolation/image_reader_process.h)
// can hand one back. Only the isolated importer (assimp_reader.h) uses it; both ends are the
// same build of meso.
#pragma once

#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <span>
#include <string>
#include <vector>

namespace meso {

std::vector<char> encodeMesh(const Mesh& mesh);

// Fails on a truncated or malformed stream (a child that died while writing).
Result<Mesh> decodeMesh(std::span<const char> bytes, const std::string& path);

} // namespace meso
