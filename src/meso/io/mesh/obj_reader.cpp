#include <meso/io/mesh/obj_reader.h>

#include <meso/core/huge_pages.h>
#include <meso/core/parallel.h>
#include <meso/io/mapped_file.h>
#include <meso/io/mesh/obj_chunk.h>
#include <meso/io/mesh/mtl_reader.h>
#include <meso/io/text_scan.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <unordered_map>

namespace meso {

namespace {

constexpr uint32_t kNone = kObjNoIndex;

// Concatenates one per-chunk array into `out`, in chunk order, in parallel.
template <class T, class Member>
void gather(const std::vector<ObjChunk>& chunks, Member member, const std::vector<size_t>& base,
            ChunkVector<T>& out) {
    out.resize(base.back()); // fresh zero pages: no serial fill
    parallelFor(chunks.size(), 1, [&](size_t begin, size_t end) {
        for (size_t c = begin; c < end; ++c) {
            const auto& part = chunks[c].*member;
            if (!part.empty()) std::memcpy(&out[base[c]], part.data(), part.size() * sizeof(T));
        }
    });
}

template <class Member>
std::vector<size_t> prefixCounts(const std::vector<ObjChunk>& chunks, Member member) {
    std::vector<size_t> base(chunks.size() + 1, 0);
    for (size_t c = 0; c < chunks.size(); ++c) base[c + 1] = base[c] + (chunks[c].*member).size();
    return base;
}

// Per triangle, an index into `names` for the statement of `kind` in force; names are added in
// order of first use. Triangles before the first such statement are named "default". Returns
// nothing when the file has no statement of that kind.
std::vector<uint32_t> nameTriangles(const std::vector<ObjChunk>& chunks, ObjStatement::Kind kind,
                                    size_t triangleCount, std::vector<std::string>& names) {
    bool any = false;
    for (const ObjChunk& chunk : chunks)
        for (const ObjStatement& s : chunk.statements) any |= s.kind == kind;
    if (!any) return {};
    std::vector<uint32_t> perTriangle;
    perTriangle.reserve(triangleCount);
    std::unordered_map<std::string, uint32_t> ids;
    static const std::string kDefault = "default";
    std::string current = kDefault;
    uint32_t currentId = kNone;
    for (const ObjChunk& chunk : chunks) {
        size_t next = 0;
        // Applies the chunk's statements that come before face `face` (all of them for
        // faceSides.size(): a statement after the chunk's last face holds for the next chunk).
        const auto applyUpTo = [&](size_t face) {
            for (; next < chunk.statements.size() && chunk.statements[next].face <= face; ++next) {
                const ObjStatement& s = chunk.statements[next];
                if (s.kind != kind) continue;
                const std::string& name = s.name.empty() ? kDefault : s.name;
                if (name != current) current = name, currentId = kNone;
            }
        };
        for (size_t f = 0; f < chunk.faceSides.size(); ++f) {
            applyUpTo(f);
            if (chunk.faceSides[f] < 3) continue;
            if (currentId == kNone) {
                const auto [it, added] = ids.try_emplace(current, uint32_t(names.size()));
                if (added) names.push_back(current);
                currentId = it->second;
            }
            perTriangle.insert(perTriangle.end(), chunk.faceSides[f] - 2, currentId);
        }
        applyUpTo(chunk.faceSides.size());
    }
    return perTriangle;
}

// The materials the triangles name, with their definitions from the mtllib files.
std::vector<MeshMaterial> resolveMaterials(const std::vector<ObjChunk>& chunks,
                                           const std::vector<std::string>& names,
                                           const std::string& path, bool readLibraries) {
    std::map<std::string, MeshMaterial> defined;
    if (readLibraries) {
        const std::filesystem::path folder = std::filesystem::path(path).parent_path();
        for (const ObjChunk& chunk : chunks)
            for (const ObjStatement& s : chunk.statements) {
                if (s.kind != ObjStatement::kLibrary) continue;
                TextScanner words(std::span<const char>(s.name.data(), s.name.size()));
                words.nextLine();
                for (std::string_view w = words.word(); !w.empty(); w = words.word()) {
                    const std::filesystem::path library = folder / std::string(w);
                    // A missing library leaves its materials at their defaults.
                    Result<MappedFile> file = MappedFile::open(library.string());
                    if (!file) continue;
                    for (MeshMaterial& m : parseMtl(file->bytes(), library.parent_path().string()))
                        defined[m.name] = std::move(m);
                }
            }
    }
    std::vector<MeshMaterial> materials;
    for (const std::string& name : names) {
        const auto it = defined.find(name);
        if (it != defined.end()) {
            materials.push_back(it->second);
            continue;
        }
        MeshMaterial undefined; // as a newmtl with no statements
        undefined.name = name;
        undefined.metallicFactor = 0;
        materials.push_back(std::move(undefined));
    }
    return materials;
}

// Per chunk: how many triangle corners its faces make (faces of fewer than 3 sides make none).
struct ChunkCheck {
    bool relativeBeforeStart = false, positionRange = false, otherRange = false;
    bool anyNormal = false, anyUv = false;
    size_t corners = 0;
};

// The vertices of a file whose faces name positions only: one per position a face uses, in
// order of first use, as the serial weld below would number them. On all cores: each position
// keeps the first corner that names it (an atomic minimum: the same at any thread count), each
// chunk numbers its first uses in corner order from the count of the chunks before, and the
// triangle corners are written from that. `source` gets each vertex's file position.
void weldPositions(const std::vector<ObjChunk>& chunks, const std::vector<ChunkCheck>& checks,
                   size_t positionCount, size_t cornerCount, std::vector<uint32_t>& indices,
                   std::vector<uint32_t>& source) {
    std::vector<size_t> fileCorner(chunks.size() + 1, 0), triangleCorner(chunks.size() + 1, 0);
    for (size_t c = 0; c < chunks.size(); ++c) {
        fileCorner[c + 1] = fileCorner[c] + chunks[c].cornerCount();
        triangleCorner[c + 1] = triangleCorner[c] + checks[c].corners;
    }
    // Face by face, the corners that make triangles (a face of fewer than 3 sides makes none).
    const auto eachUsedCorner = [&](size_t c, const auto& visit) {
        const ObjChunk& chunk = chunks[c];
        size_t k = 0;
        for (const uint32_t sides : chunk.faceSides) {
            if (sides >= 3)
                for (size_t i = 0; i < sides; ++i) visit(k + i, chunk.cornerPositions[k + i]);
            k += sides;
        }
    };
    std::vector<uint32_t> first;
    assignHugePages(first, positionCount, kNone);
    parallelFor(chunks.size(), 1, [&](size_t begin, size_t end) {
        for (size_t c = begin; c < end; ++c)
            eachUsedCorner(c, [&](size_t k, uint32_t p) {
                const uint32_t corner = uint32_t(fileCorner[c] + k);
                std::atomic_ref<uint32_t> slot(first[p]);
                uint32_t seen = slot.load(std::memory_order_relaxed);
                while (corner < seen &&
                       !slot.compare_exchange_weak(seen, corner, std::memory_order_relaxed)) {
                }
            });
    });
    std::vector<size_t> firstUses(chunks.size() + 1, 0);
    parallelFor(chunks.size(), 1, [&](size_t begin, size_t end) {
        for (size_t c = begin; c < end; ++c) {
            size_t n = 0;
            eachUsedCorner(c, [&](size_t k, uint32_t p) { n += first[p] == fileCorner[c] + k; });
            firstUses[c + 1] = n;
        }
    });
    for (size_t c = 0; c < chunks.size(); ++c) firstUses[c + 1] += firstUses[c];
    reserveHugePages(source, firstUses.back());
    source.resize(firstUses.back());
    parallelFor(chunks.size(), 1, [&](size_t begin, size_t end) {
        for (size_t c = begin; c < end; ++c) {
            size_t v = firstUses[c];
            eachUsedCorner(c, [&](size_t k, uint32_t p) {
                if (first[p] == fileCorner[c] + k) source[v++] = p;
            });
        }
    });
    // Every first use is numbered now: `first` becomes position -> vertex.
    parallelFor(source.size(), 1 << 16, [&](size_t begin, size_t end) {
        for (size_t v = begin; v < end; ++v) first[source[v]] = uint32_t(v);
    });
    reserveHugePages(indices, cornerCount);
    indices.resize(cornerCount);
    parallelFor(chunks.size(), 1, [&](size_t begin, size_t end) {
        for (size_t c = begin; c < end; ++c) {
            const ObjChunk& chunk = chunks[c];
            const uint32_t* face = chunk.cornerPositions.data();
            uint32_t* out = indices.data() + triangleCorner[c];
            for (const uint32_t sides : chunk.faceSides) {
                for (uint32_t k = 1; k + 1 < sides; ++k) {
                    *out++ = first[face[0]];
                    *out++ = first[face[k]];
                    *out++ = first[face[k + 1]];
                }
                face += sides;
            }
        }
    });
}

// The general weld: the vertices made from one file position are chained from it; most
// positions have one or two, so finding a corner's vertex is a short walk, and the arrays are
// touched nearly in file order. Serial, in corner order.
void weldCorners(const std::vector<ObjChunk>& chunks, size_t positionCount, size_t cornerCount,
                 bool anyUv, bool anyNormal, std::vector<uint32_t>& indices,
                 std::vector<uint32_t>& source, std::vector<uint32_t>& sourceUv,
                 std::vector<uint32_t>& sourceNormal) {
    std::vector<uint32_t> firstVertex, next;
    assignHugePages(firstVertex, positionCount, kNone);
    const size_t expectedVertices = positionCount + positionCount / 4;
    for (auto* v : {&source, &sourceUv, &sourceNormal, &next})
        reserveHugePages(*v, expectedVertices);
    reserveHugePages(indices, cornerCount);
    const auto addCorner = [&](const ObjCorner& k) {
        uint32_t* link = &firstVertex[k.position];
        while (*link != kNone) {
            if (sourceUv[*link] == k.uv && sourceNormal[*link] == k.normal) {
                indices.push_back(*link);
                return;
            }
            link = &next[*link];
        }
        const uint32_t vertex = uint32_t(source.size());
        *link = vertex;
        source.push_back(k.position);
        sourceUv.push_back(k.uv);
        sourceNormal.push_back(k.normal);
        next.push_back(kNone);
        indices.push_back(vertex);
    };
    for (const ObjChunk& chunk : chunks) {
        size_t face = 0;
        for (const uint32_t sides : chunk.faceSides) {
            for (uint32_t k = 1; k + 1 < sides; ++k) {
                addCorner(chunk.corner(face));
                addCorner(chunk.corner(face + k));
                addCorner(chunk.corner(face + k + 1));
            }
            face += sides;
        }
    }
    if (!anyUv) sourceUv.clear();
    if (!anyNormal) sourceNormal.clear();
}

} // namespace

Result<Mesh> parseObj(std::span<const char> text, const std::string& path,
                      const ObjParseOptions& options) {
    const size_t chunkBytes =
        options.chunkBytes ? options.chunkBytes : std::max(size_t(1) << 20, text.size() / 16);
    const std::vector<std::span<const char>> pieces = splitObjAtLines(text, chunkBytes);
    std::vector<ObjChunk> chunks(pieces.size());
    parallelFor(pieces.size(), 1, [&](size_t begin, size_t end) {
        for (size_t c = begin; c < end; ++c) parseObjChunk(pieces[c], chunks[c]);
    });
    if (options.textParsed) options.textParsed(); // the chunks hold all that is needed now
    size_t lineBase = 0;
    for (const ObjChunk& chunk : chunks) {
        if (chunk.error)
            return inputError(path, *chunk.error,
                              "line " + std::to_string(lineBase + chunk.errorLine));
        lineBase += chunk.lines;
    }

    const std::vector<size_t> positionBase = prefixCounts(chunks, &ObjChunk::positions);
    const std::vector<size_t> uvBase = prefixCounts(chunks, &ObjChunk::uvs);
    const std::vector<size_t> normalBase = prefixCounts(chunks, &ObjChunk::normals);
    const size_t positionCount = positionBase.back(), uvCount = uvBase.back(),
                 normalCount = normalBase.back();
    if (positionCount >= kNone || uvCount >= kNone || normalCount >= kNone)
        return inputError(path, "more than 4 billion vertices");

    // Move the chunk-relative indices by the counts before, and check every index against the
    // file's counts (forward references are allowed, as in every OBJ reader).
    std::vector<ChunkCheck> checks(chunks.size());
    parallelFor(chunks.size(), 1, [&](size_t begin, size_t end) {
        for (size_t c = begin; c < end; ++c) {
            ObjChunk& chunk = chunks[c];
            ChunkCheck& check = checks[c];
            const size_t bases[3] = {positionBase[c], uvBase[c], normalBase[c]};
            for (const size_t w : chunk.relativeFields) {
                uint32_t& word = chunk.field(int(w % 4))[w / 4];
                const int64_t value = int64_t(int32_t(word)) + int64_t(bases[w % 4]);
                check.relativeBeforeStart |= value < 0;
                word = value < 0 ? 0 : uint32_t(value);
            }
            for (const uint32_t k : chunk.cornerPositions)
                check.positionRange |= k >= positionCount;
            for (const uint32_t k : chunk.cornerUvs) {
                check.otherRange |= k != kNone && k >= uvCount;
                check.anyUv |= k != kNone;
            }
            for (const uint32_t k : chunk.cornerNormals) {
                check.otherRange |= k != kNone && k >= normalCount;
                check.anyNormal |= k != kNone;
            }
            for (const uint32_t sides : chunk.faceSides)
                check.corners += sides >= 3 ? 3 * size_t(sides - 2) : 0;
        }
    });
    size_t cornerCount = 0;
    bool anyNormal = false, anyUv = false;
    for (const ChunkCheck& check : checks) {
        if (check.relativeBeforeStart)
            return inputError(path, "negative face index before the first vertex");
        if (check.positionRange) return inputError(path, "vertex index out of range");
        if (check.otherRange) return inputError(path, "normal or UV index out of range");
        cornerCount += check.corners;
        anyNormal |= check.anyNormal;
        anyUv |= check.anyUv;
    }
    if (cornerCount == 0) return inputError(path, "mesh has no triangles");
    if (cornerCount >= kNone) return inputError(path, "more than 4 billion triangle corners");

    ChunkVector<glm::vec3> filePositions, fileNormals, fileColors;
    ChunkVector<glm::vec2> fileUvs;
    gather(chunks, &ObjChunk::positions, positionBase, filePositions);
    if (anyUv) gather(chunks, &ObjChunk::uvs, uvBase, fileUvs);
    if (anyNormal) gather(chunks, &ObjChunk::normals, normalBase, fileNormals);
    bool anyColor = false;
    for (const ObjChunk& chunk : chunks) anyColor |= !chunk.colors.empty();
    if (anyColor) {
        for (size_t c = 0; c < chunks.size(); ++c)
            if (chunks[c].colors.empty())
                chunks[c].colors.assign(chunks[c].positions.size(), glm::vec3(1.0f));
        gather(chunks, &ObjChunk::colors, positionBase, fileColors);
    }

    // A meso vertex is one distinct (position, UV, normal) index triple, in order of first use.
    // Per vertex: its file position, and its UV and normal indices where the file has any.
    std::vector<uint32_t> source, sourceUv, sourceNormal;
    Mesh mesh;
    if (!anyUv && !anyNormal)
        weldPositions(chunks, checks, positionCount, cornerCount, mesh.indices, source);
    else
        weldCorners(chunks, positionCount, cornerCount, anyUv, anyNormal, mesh.indices, source,
                    sourceUv, sourceNormal);
    const size_t triangleCount = cornerCount / 3;
    mesh.trianglePart = nameTriangles(chunks, ObjStatement::kPart, triangleCount, mesh.partNames);
    std::vector<std::string> materialNames;
    mesh.triangleMaterial =
        nameTriangles(chunks, ObjStatement::kMaterial, triangleCount, materialNames);
    mesh.materials = resolveMaterials(chunks, materialNames, path, options.readMaterialLibraries);
    chunks.clear(); // frees the parsed faces before the vertex arrays grow
    const size_t vertexCount = source.size();
    // One spare element of room: the ray scene pads the positions with one vertex.
    reserveHugePages(mesh.positions, vertexCount + 1);
    mesh.positions.assign(vertexCount, glm::vec3(0.0f));
    if (anyNormal) assignHugePages(mesh.normals, vertexCount, glm::vec3(0.0f));
    std::vector<glm::vec2> uvs;
    if (anyUv) assignHugePages(uvs, vertexCount, glm::vec2(0.0f));
    if (anyColor) mesh.colorSets.emplace_back(vertexCount, glm::vec4(1.0f));
    parallelFor(vertexCount, 1 << 14, [&](size_t begin, size_t end) {
        for (size_t v = begin; v < end; ++v) {
            mesh.positions[v] = filePositions[source[v]];
            // Corners without a normal are filled below from the faces.
            if (anyNormal && sourceNormal[v] != kNone)
                mesh.normals[v] = fileNormals[sourceNormal[v]];
            if (anyUv && sourceUv[v] != kNone) uvs[v] = fileUvs[sourceUv[v]];
            if (anyColor) mesh.colorSets[0][v] = glm::vec4(fileColors[source[v]], 1.0f);
        }
    });
    if (anyUv) mesh.uvSets.push_back(std::move(uvs));
    if (anyNormal) {
        // Corners without a normal (or with a zero one) take the area-weighted face normal sum.
        bool missing = false;
        for (const glm::vec3& n : mesh.normals) missing |= n == glm::vec3(0.0f);
        if (missing) {
            const std::vector<glm::vec3> computed = computeVertexNormals(mesh);
            for (size_t i = 0; i < mesh.normals.size(); ++i)
                if (mesh.normals[i] == glm::vec3(0.0f)) mesh.normals[i] = computed[i];
        }
    }
    MESO_TRY(validateMesh(mesh, path));
    return mesh;
}

Result<Mesh> readObj(const std::string& path) {
    Result<MappedFile> file = MappedFile::open(path);
    if (!file) return file.error();
    ObjParseOptions options;
    options.textParsed = [&file] { *file = MappedFile(); };
    return parseObj(file->bytes(), path, options);
}

} // namespace meso
