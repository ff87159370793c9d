// A Mesh as a flat byte stream, so that a child process can hand one back through a pipe.
// Only the isolated importer (assimp_reader.h) uses it; both ends are the same build of meso.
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
