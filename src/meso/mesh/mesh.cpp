#include <meso/mesh/mesh.h>

#include <meso/core/huge_pages.h>
#include <meso/core/parallel.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace meso {

namespace {

// Items per chunk of the parallel passes over a mesh's arrays (fixed: results never depend on
// the thread count; min, max and "first bad" combine the same in any order).
constexpr size_t kChunk = size_t(1) << 16;

// The smallest i in [0, count) for which bad(i) holds, or count: each chunk finds its first,
// the chunks are combined in order.
template <class Bad>
size_t firstWhere(size_t count, const Bad& bad) {
    std::vector<size_t> first(chunkCount(count, kChunk), count);
    parallelFor(count, kChunk, [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i)
            if (bad(i)) {
                first[begin / kChunk] = i;
                return;
            }
    });
    for (const size_t f : first)
        if (f < count) return f;
    return count;
}

template <class Vec>
bool allFinite(const std::vector<Vec>& values, size_t& bad) {
    // Branch-free per element: the chunk's test vectorizes; the element is found afterwards.
    bad = firstWhere(values.size(), [&](size_t i) {
        bool finite = true;
        for (int k = 0; k < Vec::length(); ++k) finite &= std::isfinite(values[i][k]);
        return !finite;
    });
    return bad == values.size();
}

} // namespace

Bounds computeBounds(const Mesh& mesh) {
    const size_t n = mesh.positions.size();
    std::vector<Bounds> chunks(chunkCount(n, kChunk));
    parallelFor(n, kChunk, [&](size_t begin, size_t end) {
        Bounds b;
        for (size_t i = begin; i < end; ++i) {
            b.min = glm::min(b.min, mesh.positions[i]);
            b.max = glm::max(b.max, mesh.positions[i]);
        }
        chunks[begin / kChunk] = b;
    });
    Bounds bounds;
    for (const Bounds& b : chunks) {
        bounds.min = glm::min(bounds.min, b.min);
        bounds.max = glm::max(bounds.max, b.max);
    }
    return bounds;
}

size_t firstIndexOutOfRange(const std::vector<uint32_t>& indices, size_t vertexCount) {
    return firstWhere(indices.size(), [&](size_t i) { return indices[i] >= vertexCount; });
}

size_t firstNonFinite(const std::vector<glm::vec3>& values) {
    size_t bad = 0;
    return allFinite(values, bad) ? values.size() : bad;
}

Status validateMesh(const Mesh& mesh, const std::string& path) {
    if (mesh.indices.empty() || mesh.positions.empty())
        return inputError(path, "mesh has no triangles");
    if (mesh.indices.size() % 3 != 0) return inputError(path, "index count is not a multiple of 3");
    const size_t n = mesh.positions.size();
    if (const size_t i = firstIndexOutOfRange(mesh.indices, n); i < mesh.indices.size())
        return inputError(path, "vertex index out of range", "triangle " + std::to_string(i / 3));
    if (!mesh.normals.empty() && mesh.normals.size() != n)
        return inputError(path, "normal count differs from vertex count");
    if (!mesh.tangents.empty() && mesh.tangents.size() != n)
        return inputError(path, "tangent count differs from vertex count");
    for (const auto& uvs : mesh.uvSets)
        if (uvs.size() != n) return inputError(path, "UV count differs from vertex count");
    for (const auto& colors : mesh.colorSets)
        if (colors.size() != n) return inputError(path, "colour count differs from vertex count");
    const auto checkPerTriangle = [&](const std::vector<uint32_t>& ids, size_t names,
                                      const char* what) -> Status {
        if (ids.empty() && names == 0) return {};
        if (ids.size() != mesh.triangleCount())
            return inputError(path, std::string(what) + " count differs from triangle count");
        if (const size_t t = firstIndexOutOfRange(ids, names); t < ids.size())
            return inputError(path, std::string(what) + " index out of range",
                              "triangle " + std::to_string(t));
        return {};
    };
    MESO_TRY(checkPerTriangle(mesh.trianglePart, mesh.partNames.size(), "part"));
    MESO_TRY(checkPerTriangle(mesh.triangleMaterial, mesh.materials.size(), "material"));
    size_t bad = 0;
    if (!allFinite(mesh.positions, bad))
        return inputError(path, "NaN or infinite position", "vertex " + std::to_string(bad));
    if (!allFinite(mesh.normals, bad))
        return inputError(path, "NaN or infinite normal", "vertex " + std::to_string(bad));
    for (const auto& uvs : mesh.uvSets)
        if (!allFinite(uvs, bad))
            return inputError(path, "NaN or infinite UV", "vertex " + std::to_string(bad));
    return {};
}

std::vector<glm::vec3> computeVertexNormals(const Mesh& mesh) {
    // Each vertex sums its triangles' cross products in triangle order, as one serial loop
    // would, so the bits never depend on the threads: the vertices are cut into fixed blocks,
    // and each block adds the triangles of every triangle chunk whose corners reach into it,
    // in order, skipping corners outside the block. A mesh stored in any spatial order touches
    // each block from a few chunks; one whose chunks each span every block (a shuffled mesh)
    // would make the blocks repeat the whole loop, so it runs serially instead.
    const size_t vertices = mesh.positions.size(), triangles = mesh.triangleCount();
    // In huge pages: a sculpt's normals are hundreds of megabytes, and a VM's first touch of
    // 4 KiB pages costs more than the sums.
    std::vector<glm::vec3> normals;
    assignHugePages(normals, vertices, glm::vec3(0.0f));
    constexpr size_t kBlock = size_t(1) << 16; // vertices per block
    const size_t chunks = chunkCount(triangles, kChunk), blocks = chunkCount(vertices, kBlock);
    std::vector<uint32_t> lowest(chunks), highest(chunks);
    parallelFor(triangles, kChunk, [&](size_t begin, size_t end) {
        uint32_t lo = std::numeric_limits<uint32_t>::max(), hi = 0;
        for (size_t c = 3 * begin; c < 3 * end; ++c) {
            lo = std::min(lo, mesh.indices[c]);
            hi = std::max(hi, mesh.indices[c]);
        }
        lowest[begin / kChunk] = lo, highest[begin / kChunk] = hi;
    });
    // Per block, the chunks that reach into it (in order) and the triangles they add.
    std::vector<std::vector<uint32_t>> reaching(blocks);
    size_t work = 0;
    for (size_t c = 0; c < chunks; ++c)
        for (size_t b = lowest[c] / kBlock; b <= highest[c] / kBlock && b < blocks; ++b) {
            reaching[b].push_back(uint32_t(c));
            work += std::min(kChunk, triangles - c * kChunk);
        }
    const auto add = [&](size_t t, size_t first, size_t last) {
        const uint32_t* v = &mesh.indices[3 * t];
        // The cross product's length is twice the area: area weighting for free.
        const glm::vec3 n = glm::cross(mesh.positions[v[1]] - mesh.positions[v[0]],
                                       mesh.positions[v[2]] - mesh.positions[v[0]]);
        for (int k = 0; k < 3; ++k)
            if (v[k] >= first && v[k] < last) normals[v[k]] += n;
    };
    if (work <= 4 * triangles + kChunk) {
        parallelFor(blocks, 1, [&](size_t begin, size_t end) {
            for (size_t b = begin; b < end; ++b) {
                const size_t first = b * kBlock, last = std::min(vertices, first + kBlock);
                for (const uint32_t c : reaching[b])
                    for (size_t t = c * kChunk; t < std::min(triangles, (c + 1) * kChunk); ++t)
                        add(t, first, last);
            }
        });
    } else {
        for (size_t t = 0; t < triangles; ++t) add(t, 0, vertices);
    }
    parallelFor(vertices, kChunk, [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            glm::vec3& n = normals[i];
            const float len = glm::length(n);
            n = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
        }
    });
    return normals;
}

} // namespace meso
