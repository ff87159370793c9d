#include <meso/io/mesh/ply_reader.h>

#include <meso/core/huge_pages.h>
#include <meso/core/parallel.h>
#include <meso/io/mapped_file.h>
#include <meso/io/mesh/ply_header.h>
#include <meso/io/text_scan.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>

namespace meso {

namespace {

// Largest value an integer colour channel of this type holds (1 for floats).
double colorScale(PlyType t) {
    switch (t) {
    case PlyType::kInt8: return 127.0;
    case PlyType::kUint8: return 255.0;
    case PlyType::kInt16: return 32767.0;
    case PlyType::kUint16: return 65535.0;
    case PlyType::kInt32: return 2147483647.0;
    case PlyType::kUint32: return 4294967295.0;
    default: return 1.0;
    }
}

// Reads the values of one element instance after another, from binary or ascii data.
class PlyValueReader {
public:
    PlyValueReader(std::span<const char> data, PlyFormat format)
        : mPos(data.data()), mEnd(data.data() + data.size()), mFormat(format) {}

    size_t remaining() const { return size_t(mEnd - mPos); }
    const char* position() const { return mPos; }
    void skipBytes(size_t n) { mPos += n; }

    // False at the end of the data or on a bad ascii word.
    bool read(PlyType type, double& value) {
        if (mFormat == PlyFormat::kAscii) return readAscii(value);
        const size_t size = plyTypeSize(type);
        if (remaining() < size) return false;
        value = decodeBinary(mPos, type, mFormat == PlyFormat::kBinaryBig);
        mPos += size;
        return true;
    }

    static double decodeBinary(const char* p, PlyType type, bool bigEndian) {
        unsigned char b[8];
        const size_t size = plyTypeSize(type);
        std::memcpy(b, p, size);
        if (bigEndian != (std::endian::native == std::endian::big))
            for (size_t i = 0; i < size / 2; ++i) std::swap(b[i], b[size - 1 - i]);
        switch (type) {
        case PlyType::kInt8: return double(int8_t(b[0]));
        case PlyType::kUint8: return double(b[0]);
        case PlyType::kInt16: {
            int16_t v;
            std::memcpy(&v, b, 2);
            return v;
        }
        case PlyType::kUint16: {
            uint16_t v;
            std::memcpy(&v, b, 2);
            return v;
        }
        case PlyType::kInt32: {
            int32_t v;
            std::memcpy(&v, b, 4);
            return v;
        }
        case PlyType::kUint32: {
            uint32_t v;
            std::memcpy(&v, b, 4);
            return v;
        }
        case PlyType::kFloat32: {
            float v;
            std::memcpy(&v, b, 4);
            return double(v);
        }
        case PlyType::kFloat64: {
            double v;
            std::memcpy(&v, b, 8);
            return v;
        }
        }
        return 0;
    }

private:
    bool readAscii(double& value) {
        while (mPos < mEnd && (TextScanner::isBlank(*mPos) || *mPos == '\n')) ++mPos;
        const char* p = mPos;
        if (p < mEnd && *p == '+') ++p;
        const auto [end, ec] = std::from_chars(p, mEnd, value);
        if (ec != std::errc() || (end < mEnd && !TextScanner::isBlank(*end) && *end != '\n'))
            return false;
        mPos = end;
        return true;
    }

    const char* mPos;
    const char* mEnd;
    PlyFormat mFormat;
};

// Where each attribute meso keeps sits among a vertex's properties (-1: absent).
struct VertexLayout {
    int position[3] = {-1, -1, -1}, normal[3] = {-1, -1, -1}, uv[2] = {-1, -1};
    int color[4] = {-1, -1, -1, -1};
};

VertexLayout vertexLayout(const PlyElement& vertex) {
    VertexLayout l;
    for (int i = 0; i < int(vertex.properties.size()); ++i) {
        const PlyProperty& p = vertex.properties[size_t(i)];
        if (p.isList) continue;
        const std::string& n = p.name;
        if (n == "x")
            l.position[0] = i;
        else if (n == "y")
            l.position[1] = i;
        else if (n == "z")
            l.position[2] = i;
        else if (n == "nx")
            l.normal[0] = i;
        else if (n == "ny")
            l.normal[1] = i;
        else if (n == "nz")
            l.normal[2] = i;
        else if (n == "u" || n == "s" || n == "texture_u" || n == "texture_s")
            l.uv[0] = i;
        else if (n == "v" || n == "t" || n == "texture_v" || n == "texture_t")
            l.uv[1] = i;
        else if (n == "red" || n == "diffuse_red" || n == "r")
            l.color[0] = i;
        else if (n == "green" || n == "diffuse_green" || n == "g")
            l.color[1] = i;
        else if (n == "blue" || n == "diffuse_blue" || n == "b")
            l.color[2] = i;
        else if (n == "alpha" || n == "a")
            l.color[3] = i;
    }
    return l;
}

bool allPresent(const int* slots, int count) {
    for (int i = 0; i < count; ++i)
        if (slots[i] < 0) return false;
    return true;
}

struct VertexData {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs;
    std::vector<glm::vec4> colors;
};

// Stores the values of vertex v (one double per property) into the arrays.
void storeVertex(const VertexLayout& l, const PlyElement& e, const double* values, size_t v,
                 VertexData& out) {
    const auto at = [&](int slot) { return float(values[slot]); };
    out.positions[v] = glm::vec3(at(l.position[0]), at(l.position[1]), at(l.position[2]));
    if (!out.normals.empty())
        out.normals[v] = glm::vec3(at(l.normal[0]), at(l.normal[1]), at(l.normal[2]));
    if (!out.uvs.empty()) out.uvs[v] = glm::vec2(at(l.uv[0]), at(l.uv[1]));
    if (!out.colors.empty()) {
        glm::vec4 c(1.0f);
        for (int k = 0; k < 4; ++k)
            if (l.color[k] >= 0)
                c[k] =
                    float(values[l.color[k]] / colorScale(e.properties[size_t(l.color[k])].type));
        out.colors[v] = c;
    }
}

// True where every vertex slot meso keeps is a float32 and the vertex has no colours: such
// records are read by readFloatRecords.
bool floatRecords(const VertexLayout& l, const PlyElement& e) {
    if (l.color[0] >= 0 || l.color[1] >= 0 || l.color[2] >= 0 || l.color[3] >= 0) return false;
    const auto isFloat = [&](int slot) {
        return slot < 0 || e.properties[size_t(slot)].type == PlyType::kFloat32;
    };
    for (int k = 0; k < 3; ++k)
        if (!isFloat(l.position[k]) || !isFloat(l.normal[k])) return false;
    return isFloat(l.uv[0]) && isFloat(l.uv[1]);
}

// Little-endian float32 records into positions (and normals and UVs where `vertices` has room
// for them), in parallel blocks.
void readFloatRecords(const VertexLayout& l, const std::vector<size_t>& offsets, size_t stride,
                      const char* base, size_t count, VertexData& vertices) {
    const auto at = [&](int slot) { return offsets[size_t(slot)]; };
    const bool normals = !vertices.normals.empty(), uvs = !vertices.uvs.empty();
    if (stride == 12 && at(l.position[0]) == 0 && at(l.position[1]) == 4 &&
        at(l.position[2]) == 8 && !normals && !uvs) {
        parallelFor(count, 1 << 16, [&](size_t begin, size_t end) {
            std::memcpy(&vertices.positions[begin], base + begin * 12, (end - begin) * 12);
        });
        return;
    }
    const size_t p[3] = {at(l.position[0]), at(l.position[1]), at(l.position[2])};
    const size_t n[3] = {normals ? at(l.normal[0]) : 0, normals ? at(l.normal[1]) : 0,
                         normals ? at(l.normal[2]) : 0};
    const size_t t[2] = {uvs ? at(l.uv[0]) : 0, uvs ? at(l.uv[1]) : 0};
    parallelFor(count, 1 << 16, [&](size_t begin, size_t end) {
        const auto load = [](const char* q) {
            float f;
            std::memcpy(&f, q, 4);
            return f;
        };
        for (size_t v = begin; v < end; ++v) {
            const char* r = base + v * stride;
            vertices.positions[v] = glm::vec3(load(r + p[0]), load(r + p[1]), load(r + p[2]));
            if (normals)
                vertices.normals[v] = glm::vec3(load(r + n[0]), load(r + n[1]), load(r + n[2]));
            if (uvs) vertices.uvs[v] = glm::vec2(load(r + t[0]), load(r + t[1]));
        }
    });
}

// Faces stored as a uint8 count and that many 32-bit indices, fan-triangulated into `indices`.
Status readIndexLists(PlyValueReader& reader, size_t faces, bool bigEndian, bool isSigned,
                      std::vector<uint32_t>& indices, uint64_t& maxIndex, const std::string& path) {
    const bool swap = bigEndian != (std::endian::native == std::endian::big);
    const char* p = reader.position();
    const char* end = p + reader.remaining();
    uint32_t face[256];
    uint32_t largest = 0, signBits = 0;
    for (size_t f = 0; f < faces; ++f) {
        if (p >= end)
            return inputError(path, "truncated or bad list length", "face " + std::to_string(f));
        const size_t n = uint8_t(*p++);
        if (size_t(end - p) < 4 * n)
            return inputError(path, "truncated or bad list item", "face " + std::to_string(f));
        std::memcpy(face, p, 4 * n);
        p += 4 * n;
        for (size_t k = 0; k < n; ++k) {
            if (swap) face[k] = __builtin_bswap32(face[k]);
            largest = std::max(largest, face[k]);
            signBits |= face[k];
        }
        for (size_t k = 1; k + 1 < n; ++k)
            indices.insert(indices.end(), {face[0], face[k], face[k + 1]});
    }
    if (isSigned && (signBits & 0x80000000u)) return inputError(path, "bad vertex index");
    maxIndex = std::max<uint64_t>(maxIndex, largest);
    reader.skipBytes(size_t(p - reader.position()));
    return {};
}

// readIndexLists for a file whose faces are all triangles: every record is 13 bytes (the count
// 3 and three indices), so they are decoded in parallel straight into `indices`. Returns false,
// with `indices` and the reader untouched, where a record's count is not 3 or the records do
// not fit in the file (readIndexLists then reads them, and names the face at fault), or where
// an index has the sign bit of a signed type.
bool readTriangleRecords(PlyValueReader& reader, size_t faces, bool bigEndian, bool isSigned,
                         std::vector<uint32_t>& indices, uint64_t& maxIndex) {
    constexpr size_t kRecord = 13;
    if (faces == 0 || reader.remaining() / kRecord < faces) return false;
    const bool swap = bigEndian != (std::endian::native == std::endian::big);
    const char* base = reader.position();
    indices.resize(3 * faces);
    constexpr size_t kGrain = 1 << 16;
    const size_t blocks = (faces + kGrain - 1) / kGrain;
    std::vector<uint32_t> largest(blocks, 0), signBits(blocks, 0);
    std::vector<uint8_t> bad(blocks, 0);
    // One branch-free pass per block: the byte order is a template argument, the count byte's
    // check and the range are folded into registers and looked at once per block.
    const auto decode = [&]<bool kSwap>(size_t b) {
        uint32_t most = 0, sign = 0, wrong = 0;
        const size_t end = std::min(faces, (b + 1) * kGrain);
        const unsigned char* record =
            reinterpret_cast<const unsigned char*>(base) + b * kGrain * kRecord;
        uint32_t* out = indices.data() + 3 * b * kGrain;
        for (size_t f = b * kGrain; f < end; ++f, record += kRecord, out += 3) {
            uint32_t v[3];
            std::memcpy(v, record + 1, 12);
            wrong |= uint32_t(record[0]) ^ 3u;
            for (uint32_t& x : v) {
                if constexpr (kSwap) x = __builtin_bswap32(x);
                most = std::max(most, x);
                sign |= x;
            }
            std::memcpy(out, v, 12);
        }
        largest[b] = most, signBits[b] = sign, bad[b] = uint8_t(wrong != 0);
    };
    parallelFor(blocks, 1, [&](size_t first, size_t last) {
        for (size_t b = first; b < last; ++b) {
            if (swap)
                decode.template operator()<true>(b);
            else
                decode.template operator()<false>(b);
        }
    });
    uint32_t most = 0, sign = 0;
    for (size_t b = 0; b < blocks; ++b) {
        if (bad[b]) {
            indices.clear();
            return false;
        }
        most = std::max(most, largest[b]), sign |= signBits[b];
    }
    if (isSigned && (sign & 0x80000000u)) {
        indices.clear();
        return false;
    }
    maxIndex = std::max<uint64_t>(maxIndex, most);
    reader.skipBytes(faces * kRecord);
    return true;
}

} // namespace

Result<Mesh> parsePly(std::span<const char> bytes, const std::string& path) {
    Result<PlyHeader> parsed = parsePlyHeader(bytes, path);
    if (!parsed) return parsed.error();
    const PlyHeader& header = *parsed;
    const bool binary = header.format != PlyFormat::kAscii;
    const bool bigEndian = header.format == PlyFormat::kBinaryBig;
    PlyValueReader reader(bytes.subspan(header.dataOffset), header.format);

    VertexData vertices;
    VertexLayout layout;
    size_t vertexCount = 0;
    bool sawVertices = false, sawFaces = false;
    std::vector<uint32_t> indices;
    uint64_t maxIndex = 0;
    for (const PlyElement& element : header.elements) {
        const std::string place = "element " + element.name;
        if (element.count == 0) continue;
        if (element.properties.empty())
            return inputError(path, "element without properties", place);
        // Every instance takes at least its minimum bytes (binary) or two characters per value
        // (ascii): a count beyond that is a damaged header, found before any allocation.
        const size_t perInstance = binary ? element.minimumBytes() : 2 * element.properties.size();
        // (An ascii file's last value may lack its separator: one byte of slack there.)
        if (element.count > (reader.remaining() + (binary ? 0 : 1)) / perInstance)
            return inputError(path, "element count exceeds the file's size", place);
        const size_t count = size_t(element.count);
        const bool isVertex = element.name == "vertex" && !sawVertices;
        const bool isFace = element.name == "face" && !sawFaces;
        if (isVertex) {
            sawVertices = true;
            layout = vertexLayout(element);
            if (!allPresent(layout.position, 3))
                return inputError(path, "vertex element without x, y and z", place);
            vertexCount = count;
            // One spare element of room: the ray scene pads the positions with one vertex.
            reserveHugePages(vertices.positions, count + 1);
            vertices.positions.assign(count, glm::vec3(0.0f));
            if (allPresent(layout.normal, 3))
                assignHugePages(vertices.normals, count, glm::vec3(0.0f));
            if (allPresent(layout.uv, 2)) assignHugePages(vertices.uvs, count, glm::vec2(0.0f));
            if (allPresent(layout.color, 3))
                assignHugePages(vertices.colors, count, glm::vec4(1.0f));
            if (binary && element.fixedSize()) {
                // Fixed-size records: decoded in parallel, straight from the mapped file.
                std::vector<size_t> offsets;
                size_t stride = 0;
                for (const PlyProperty& p : element.properties)
                    offsets.push_back(stride), stride += plyTypeSize(p.type);
                const char* base = reader.position();
                if (!bigEndian && floatRecords(layout, element)) {
                    // Native floats without colours (the common sculpt layout): strided loads
                    // of the slots meso keeps, no conversion, no per-value branch; x y z as the
                    // whole record is one copy.
                    readFloatRecords(layout, offsets, stride, base, count, vertices);
                    reader.skipBytes(count * stride);
                    continue;
                }
                parallelFor(count, 1 << 14, [&](size_t begin, size_t end) {
                    std::vector<double> values(element.properties.size());
                    for (size_t v = begin; v < end; ++v) {
                        const char* record = base + v * stride;
                        for (size_t k = 0; k < values.size(); ++k)
                            values[k] = PlyValueReader::decodeBinary(
                                record + offsets[k], element.properties[k].type, bigEndian);
                        storeVertex(layout, element, values.data(), v, vertices);
                    }
                });
                reader.skipBytes(count * stride);
                continue;
            }
        }
        std::vector<double> values(element.properties.size());
        int indexList = -1;
        if (isFace) {
            sawFaces = true;
            for (int k = 0; k < int(element.properties.size()); ++k)
                if (element.properties[size_t(k)].isList &&
                    (element.properties[size_t(k)].name == "vertex_indices" ||
                     element.properties[size_t(k)].name == "vertex_index"))
                    indexList = k;
            if (indexList < 0)
                return inputError(path, "face element without a vertex_indices list", place);
            reserveHugePages(indices, 3 * count);
            const PlyProperty& list = element.properties[size_t(indexList)];
            if (binary && element.properties.size() == 1 && plyTypeSize(list.countType) == 1 &&
                plyTypeSize(list.type) == 4 && list.type != PlyType::kFloat32) {
                // The common layout (a byte count, then 32-bit indices) read straight: on all
                // cores where every face is a triangle (fixed 13-byte records), else in order.
                if (readTriangleRecords(reader, count, bigEndian, list.type == PlyType::kInt32,
                                        indices, maxIndex))
                    continue;
                Status read = readIndexLists(reader, count, bigEndian, list.type == PlyType::kInt32,
                                             indices, maxIndex, path);
                if (!read) return read.error();
                continue;
            }
        }
        std::vector<uint32_t> face;
        for (size_t i = 0; i < count; ++i) {
            const auto where = [&] { return element.name + " " + std::to_string(i); };
            for (size_t k = 0; k < element.properties.size(); ++k) {
                const PlyProperty& p = element.properties[k];
                if (!p.isList) {
                    if (!reader.read(p.type, values[k]))
                        return inputError(path, "truncated or bad value", where());
                    continue;
                }
                double n = 0;
                if (!reader.read(p.countType, n) || n < 0 || n != std::floor(n))
                    return inputError(path, "truncated or bad list length", where());
                // A list cannot hold more items than there are bytes (or, in ascii, words) left.
                const size_t itemBytes = binary ? plyTypeSize(p.type) : 2;
                if (n > double(reader.remaining() / itemBytes) + 1)
                    return inputError(path, "list longer than the rest of the file", where());
                const size_t items = size_t(n);
                if (int(k) == indexList) face.resize(items);
                for (size_t j = 0; j < items; ++j) {
                    double item = 0;
                    if (!reader.read(p.type, item))
                        return inputError(path, "truncated or bad list item", where());
                    if (int(k) == indexList) {
                        if (item < 0 || item != std::floor(item) || item >= 4294967295.0)
                            return inputError(path, "bad vertex index", where());
                        face[j] = uint32_t(item);
                    }
                }
            }
            if (isVertex) storeVertex(layout, element, values.data(), i, vertices);
            if (isFace) {
                for (size_t k = 1; k + 1 < face.size(); ++k) {
                    indices.push_back(face[0]);
                    indices.push_back(face[k]);
                    indices.push_back(face[k + 1]);
                }
                for (const uint32_t index : face) maxIndex = std::max<uint64_t>(maxIndex, index);
            }
        }
    }
    if (!sawVertices || indices.empty()) return inputError(path, "mesh has no triangles");
    if (maxIndex >= vertexCount) return inputError(path, "vertex index out of range");
    Mesh mesh;
    mesh.positions = std::move(vertices.positions);
    mesh.normals = std::move(vertices.normals);
    if (!vertices.uvs.empty()) mesh.uvSets.push_back(std::move(vertices.uvs));
    if (!vertices.colors.empty()) mesh.colorSets.push_back(std::move(vertices.colors));
    mesh.indices = std::move(indices);
    MESO_TRY(validateMesh(mesh, path));
    return mesh;
}

Result<PlyCounts> parsePlyCounts(std::span<const char> bytes, const std::string& path) {
    Result<PlyHeader> header = parsePlyHeader(bytes, path);
    if (!header) return header.error();
    PlyCounts counts;
    counts.binary = header->format != PlyFormat::kAscii;
    uint64_t offset = header->dataOffset;
    bool offsetKnown = counts.binary;
    for (const PlyElement& element : header->elements) {
        if (element.name == "face" && counts.faces == 0) {
            counts.faces = element.count;
            if (offsetKnown && element.count > 0 && element.properties.size() == 1 &&
                element.properties[0].isList && plyTypeSize(element.properties[0].countType) == 1)
                counts.firstFaceOffset = offset;
            offsetKnown = false;
        }
        if (element.name == "vertex" && counts.vertices == 0) {
            counts.vertices = element.count;
            const VertexLayout layout = vertexLayout(element);
            counts.normals = allPresent(layout.normal, 3);
            counts.uvs = allPresent(layout.uv, 2);
            counts.colors = allPresent(layout.color, 3);
        }
        if (!element.fixedSize()) offsetKnown = false;
        if (offsetKnown) offset += element.count * element.minimumBytes();
    }
    return counts;
}

Result<Mesh> readPly(const std::string& path) {
    Result<MappedFile> file = MappedFile::open(path);
    if (!file) return file.error();
    return parsePly(file->bytes(), path);
}

} // namespace meso
