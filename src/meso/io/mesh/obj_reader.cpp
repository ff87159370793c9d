#include <meso/io/mesh/obj_reader.h>

#include <meso/core/huge_pages.h>
#include <meso/core/parallel.h>
#include <meso/io/mapped_file.h>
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

constexpr uint32_t kNone = 0xFFFFFFFFu;

// A face corner's file indices from 0 (0 position, 1 UV, 2 normal); kNone where it has none.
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
    // chunk has one (kNone for those without), so faces of positions alone (sculpts) take 4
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
        return {cornerPositions[k], cornerUvs.empty() ? kNone : cornerUvs[k],
                cornerNormals.empty() ? kNone : cornerNormals[k]};
    }
    ChunkVector<uint32_t>& field(int f) {
        return f == 0 ? cornerPositions : f == 1 ? cornerUvs : cornerNormals;
    }
};

// Parses the lines of one chunk with a pointer that never leaves it: numbers end at the first
// character that is not part of them, so lines need not be found first.
class ObjChunkParser {
public:
    ObjChunkParser(std::span<const char> text, ObjChunk& chunk)
        : mPos(text.data()), mEnd(text.data() + text.size()), mChunk(chunk) {
        // Upper bounds from the shortest line of each kind ("v 1 2 3\n" is 8 bytes, a corner
        // "1 " 2): reserving them costs address space only.
        const size_t n = text.size();
        mChunk.positions.reserve(n / 7 + 1);
        mChunk.normals.reserve(n / 8 + 1);
        mChunk.uvs.reserve(n / 4 + 1);
        mChunk.cornerPositions.reserve(n / 2 + 1);
        mChunk.faceSides.reserve(n / 3 + 1);
    }

    void run() {
        while (mPos < mEnd) {
            if (!parseLine()) {
                mChunk.errorLine = mChunk.lines + 1;
                break;
            }
            skipToLineEnd();
            if (mPos < mEnd) ++mPos, ++mChunk.lines;
        }
        if (!mChunk.colors.empty()) mChunk.colors.resize(mChunk.positions.size(), glm::vec3(1.0f));
    }

private:
    static bool isBlank(char c) {
        return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
    }
    bool atLineEnd() const { return mPos >= mEnd || *mPos == '\n'; }
    bool atWordEnd() const { return atLineEnd() || isBlank(*mPos); }
    void skipBlanks() {
        while (mPos < mEnd && isBlank(*mPos)) ++mPos;
    }
    void skipToLineEnd() {
        if (atLineEnd()) return;
        const void* nl = std::memchr(mPos, '\n', size_t(mEnd - mPos));
        mPos = nl ? static_cast<const char*>(nl) : mEnd;
    }
    // The rest of the line without its surrounding blanks.
    std::string restOfLine() {
        skipBlanks();
        const char* start = mPos;
        skipToLineEnd();
        const char* stop = mPos;
        while (stop > start && isBlank(stop[-1])) --stop;
        return std::string(start, size_t(stop - start));
    }

    bool fail(std::string problem) {
        mChunk.error = std::move(problem);
        return false;
    }

    // Reads up to `max` numbers (more are ignored); fails on a word that is not one or on NaN or
    // infinity.
    bool numbers(double* out, int max, int& count, const char* what) {
        count = 0;
        for (;;) {
            skipBlanks();
            if (atLineEnd() || count == max) return true;
            const char* start = mPos < mEnd && *mPos == '+' ? mPos + 1 : mPos;
            if (shortDecimal(start, out[count]) && atWordEnd()) {
                ++count; // finite by construction
                continue;
            }
            const auto [stop, ec] = std::from_chars(start, mEnd, out[count]);
            mPos = stop;
            if (ec != std::errc() || !atWordEnd())
                return fail(std::string("bad number in ") + what + " line");
            if (!std::isfinite(out[count])) return fail(std::string("NaN or infinite ") + what);
            ++count;
        }
    }

    // A plain decimal ("-0.123456", "12", "3.5": no exponent) of at most 15 significant digits
    // and at most 22 after the point, read as std::from_chars would: the digits are an exact
    // double and so is the power of ten, so one division is correctly rounded (Clinger's fast
    // path), the same double bit for bit. False, with nothing consumed, for anything else.
    bool shortDecimal(const char* p, double& value) {
        static constexpr double kPowers[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                               1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                               1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
        const bool negative = p < mEnd && *p == '-';
        p += negative;
        uint64_t digits = 0;
        int count = 0, fraction = 0;
        const char* start = p;
        while (p < mEnd && unsigned(*p - '0') < 10)
            digits = digits * 10 + uint64_t(*p++ - '0'), ++count;
        const bool integerPart = p > start;
        if (p < mEnd && *p == '.') {
            const char* dot = ++p;
            while (p < mEnd && unsigned(*p - '0') < 10)
                digits = digits * 10 + uint64_t(*p++ - '0'), ++count;
            fraction = int(p - dot);
            if (!integerPart && fraction == 0) return false;
        } else if (!integerPart) {
            return false;
        }
        if (count > 15 || fraction > 22 || (p < mEnd && (*p == 'e' || *p == 'E'))) return false;
        const double magnitude = double(digits) / kPowers[fraction];
        value = negative ? -magnitude : magnitude;
        mPos = p;
        return true;
    }

    bool parseLine() {
        skipBlanks();
        if (atLineEnd()) return true;
        const char* word = mPos;
        while (!atWordEnd()) ++mPos;
        const std::string_view keyword(word, size_t(mPos - word));
        double v[7];
        int n = 0;
        if (keyword == "v") {
            if (!numbers(v, 7, n, "position")) return false;
            if (n < 3) return fail("vertex line has fewer than 3 coordinates");
            if (n >= 6) { // x y z r g b, or x y z w r g b
                if (mChunk.colors.empty())
                    mChunk.colors.assign(mChunk.positions.size(), glm::vec3(1.0f));
                const int c = n == 6 ? 3 : 4;
                mChunk.colors.emplace_back(float(v[c]), float(v[c + 1]), float(v[c + 2]));
            } else if (!mChunk.colors.empty()) {
                mChunk.colors.emplace_back(1.0f);
            }
            mChunk.positions.emplace_back(float(v[0]), float(v[1]), float(v[2]));
        } else if (keyword == "vt") {
            if (!numbers(v, 3, n, "UV")) return false;
            if (n < 1) return fail("texture coordinate line has no coordinates");
            mChunk.uvs.emplace_back(float(v[0]), n > 1 ? float(v[1]) : 0.0f);
        } else if (keyword == "vn") {
            if (!numbers(v, 3, n, "normal")) return false;
            if (n < 3) return fail("normal line has fewer than 3 coordinates");
            mChunk.normals.emplace_back(float(v[0]), float(v[1]), float(v[2]));
        } else if (keyword == "f") {
            return parseFace();
        } else if (keyword == "o" || keyword == "g") {
            mChunk.statements.push_back(
                {ObjStatement::kPart, mChunk.faceSides.size(), restOfLine()});
        } else if (keyword == "usemtl") {
            mChunk.statements.push_back(
                {ObjStatement::kMaterial, mChunk.faceSides.size(), restOfLine()});
        } else if (keyword == "mtllib") {
            mChunk.statements.push_back(
                {ObjStatement::kLibrary, mChunk.faceSides.size(), restOfLine()});
        }
        return true; // comments and statements meso keeps nothing of (s, l, p, vp, curves)
    }

    // Index `field` (0 position, 1 UV, 2 normal) of the last corner: positive counts from 1,
    // negative back from the last entry read.
    bool index(int field, size_t localCount) {
        const size_t corner = mChunk.cornerPositions.size() - 1;
        ChunkVector<uint32_t>& words = mChunk.field(field);
        if (words.empty()) { // the chunk's first UV or normal index: room for every corner
            words.reserve(mChunk.cornerPositions.capacity());
            words.resize(corner + 1);
            std::fill(words.begin(), words.end(), kNone);
        }
        bool negative = false;
        if (mPos < mEnd && (*mPos == '-' || *mPos == '+')) negative = *mPos++ == '-';
        if (mPos >= mEnd || *mPos < '0' || *mPos > '9') return fail("bad index in face");
        uint64_t value = 0;
        while (mPos < mEnd && *mPos >= '0' && *mPos <= '9') {
            value = value * 10 + uint64_t(*mPos++ - '0');
            if (value >= kNone) return fail("face index too large");
        }
        if (value == 0) return fail("index 0 in face (OBJ counts from 1)");
        if (!negative) {
            words[corner] = uint32_t(value - 1);
            return true;
        }
        const int64_t local = int64_t(localCount) - int64_t(value);
        if (local < INT32_MIN) return fail("face index too large");
        words[corner] = uint32_t(int32_t(local));
        mChunk.relativeFields.push_back(4 * corner + size_t(field));
        return true;
    }

    bool parseFace() {
        uint32_t sides = 0;
        for (;;) {
            skipBlanks();
            if (atLineEnd()) break;
            mChunk.cornerPositions.push_back(kNone);
            if (!mChunk.cornerUvs.empty()) mChunk.cornerUvs.push_back(kNone);
            if (!mChunk.cornerNormals.empty()) mChunk.cornerNormals.push_back(kNone);
            if (!index(0, mChunk.positions.size())) return false;
            if (mPos < mEnd && *mPos == '/') {
                ++mPos;
                if (mPos < mEnd && *mPos == '/') { // v//n
                    ++mPos;
                    if (!index(2, mChunk.normals.size())) return false;
                } else if (!atWordEnd()) { // v/t or v/t/n
                    if (!index(1, mChunk.uvs.size())) return false;
                    if (mPos < mEnd && *mPos == '/') {
                        ++mPos;
                        if (!index(2, mChunk.normals.size())) return false;
                    }
                }
            }
            if (!atWordEnd()) return fail("bad face corner");
            ++sides;
        }
        mChunk.faceSides.push_back(sides);
        return true;
    }

    const char* mPos;
    const char* mEnd;
    ObjChunk& mChunk;
};

// Chunks are cut by size, then moved to the next line start: their number depends only on
// the file, never on the thread count.
std::vector<std::span<const char>> splitAtLines(std::span<const char> text, size_t chunkBytes) {
    std::vector<std::span<const char>> chunks;
    size_t begin = 0;
    while (begin < text.size()) {
        size_t end = std::min(text.size(), begin + std::max<size_t>(chunkBytes, 1));
        if (end < text.size()) {
            const void* nl = std::memchr(text.data() + end, '\n', text.size() - end);
            end = nl ? size_t(static_cast<const char*>(nl) - text.data()) + 1 : text.size();
        }
        chunks.push_back(text.subspan(begin, end - begin));
        begin = end;
    }
    return chunks;
}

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
    const std::vector<std::span<const char>> pieces = splitAtLines(text, chunkBytes);
    std::vector<ObjChunk> chunks(pieces.size());
    parallelFor(pieces.size(), 1, [&](size_t begin, size_t end) {
        for (size_t c = begin; c < end; ++c) ObjChunkParser(pieces[c], chunks[c]).run();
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
