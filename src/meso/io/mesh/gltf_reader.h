// meso's glTF 2.0 reader (.gltf with embedded or external buffers, and .glb), on tinygltf's
// parser. The default scene's nodes are walked depth first; each triangle primitive's vertices
// are moved by its node's world transform (normals by the inverse transpose, renormalized) and
// appended in that order, as one Mesh. TEXCOORD_n become UV sets, v flipped to meso's v-up
// (only the sets every primitive has are kept; likewise normals and tangents); COLOR_0 becomes a
// colour set; node names (else mesh names) name parts, and materials keep their name,
// baseColorFactor and baseColorTexture (an external image, resolved against the file's folder;
// empty for an image inside the file). Points and lines are skipped; strips and fans become
// triangles. Every accessor is checked against its buffer before it is read.
#pragma once

#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <span>
#include <string>

namespace meso {

Result<Mesh> readGltf(const std::string& path);

// Parses glTF JSON or GLB bytes in memory; `path` names them in errors and anchors external
// buffers and images. With allowExternalFiles false, external buffers are an error (the fuzzer).
Result<Mesh> parseGltf(std::span<const char> bytes, const std::string& path,
                       bool allowExternalFiles = true);

} // namespace meso
