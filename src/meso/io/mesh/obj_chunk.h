// One piece of an OBJ file parsed on its own (obj_reader.cpp cuts the file into pieces, parses
// them on every core and joins them): what a piece holds, and the parser of its lines.
#pragma once

#include <meso/core/huge_pages.h>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace meso {

// A corner without a UV or normal index.
constexpr uint32_t kObjNoIndex = 0xFFFFFFFFu;

// A face corner's file indices from 0 (0 position, 1 UV, 2 normal); kObjNoIndex where it has none.
struct ObjCorner {
    uint32_t position, uv, normal;
};

// A part, material or library statement; it applies from the chunk's face `face` on.
struct ObjStatement {
    enum Kind : uint8_t { kPart, kMaterial, kLibrary } kind;
    size_t face;
    std::string name;
};

// Chunk arrays come straight from the kernel, reserved for the most the chunk's bytes can
// hold: they never move while the chunk is parsed, and only the pages written are touched (in
// huge pages where the kernel agrees).
template <class T>
using ChunkVector = std::vector<T, ZeroedPageAllocator<T>>;

struct ObjChunk {
    ChunkVector<glm::vec3> positions, normals;
    ChunkVector<glm::vec2> uvs;
    // Per corner its position index; its UV and normal indices only where some corner of the
    // chunk has one (kObjNoIndex for those without), so faces of positions alone (sculpts) take 4
    // bytes a corner, not 12.
    ChunkVector<uint32_t> cornerPositions, cornerUvs, cornerNormals;
    ChunkVector<uint32_t> faceSides;
    std::vector<glm::vec3> colors; // empty, or one per position
    // Corner fields (4 · corner + field) holding a negative index resolved within the chunk:
    // the chunk's own count plus the file's (negative) value, still to be moved by the counts
    // of the chunks before.
    std::vector<size_t> relativeFields;
    std::vector<ObjStatement> statements;
    size_t lines = 0;                 // line breaks in the chunk
    std::optional<std::string> error; // the first problem, on line `errorLine` of the chunk
    size_t errorLine = 0;

    size_t cornerCount() const { return cornerPositions.size(); }
    ObjCorner corner(size_t k) const {
        return {cornerPositions[k], cornerUvs.empty() ? kObjNoIndex : cornerUvs[k],
                cornerNormals.empty() ? kObjNoIndex : cornerNormals[k]};
    }
    ChunkVector<uint32_t>& field(int f) {
        return f == 0 ? cornerPositions : f == 1 ? cornerUvs : cornerNormals;
    }
};

// Cuts `text` into pieces of about `chunkBytes`, each moved on to the next line start: their
// number depends only on the file, never on the thread count.
std::vector<std::span<const char>> splitObjAtLines(std::span<const char> text, size_t chunkBytes);

// Parses the lines of one piece into `chunk` (its indices as the file gives them, negative ones
// listed in relativeFields); the first problem goes to chunk.error, on chunk.errorLine.
void parseObjChunk(std::span<const char> text, ObjChunk& chunk);

} // namespace meso
