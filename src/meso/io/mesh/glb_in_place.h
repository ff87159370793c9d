// Reading a GLB's binary chunk where it lies in the file, not through tinygltf's copy of it.
#pragma once

#include <optional>
#include <span>
#include <vector>

namespace meso {

// A GLB whose BIN chunk stays where it is: tinygltf copies buffer 0 out of the BIN chunk (a
// fresh vector as big as the mesh, filled twice, whose pages cost more than the parse on a
// VM), so it gets the same JSON with buffer 0 shrunk to a 4-byte stand-in instead, and meso
// reads the real bytes in place. Empty when the file is not a plain two-chunk GLB whose first
// buffer is the BIN chunk, or when an image lies in a buffer; tinygltf then reads the file as
// it is (and names what is wrong).
struct InPlaceGlb {
    std::vector<unsigned char> container; // header, edited JSON chunk, stand-in BIN chunk
    std::span<const unsigned char> bin;   // buffer 0's bytes in the caller's file
};
std::optional<InPlaceGlb> inPlaceGlb(std::span<const unsigned char> file);

} // namespace meso
