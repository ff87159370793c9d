#include <meso/io/mesh/mesh_size.h>

#include <meso/core/text.h>
#include <meso/io/mapped_file.h>
#include <meso/io/mesh/ply_reader.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

namespace meso {

namespace {

// Bytes [offset, offset + count) of the file (fewer at its end).
std::vector<char> readAt(int fd, uint64_t offset, size_t count) {
    std::vector<char> bytes(count);
    size_t got = 0;
    while (got < count) {
        const ssize_t n = ::pread(fd, bytes.data() + got, count - got, off_t(offset + got));
        if (n <= 0) break;
        got += size_t(n);
    }
    bytes.resize(got);
    return bytes;
}

class File {
public:
    explicit File(const std::string& path) : mFd(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {}
    ~File() {
        if (mFd >= 0) ::close(mFd);
    }
    File(const File&) = delete;
    File& operator=(const File&) = delete;
    int fd() const { return mFd; }

private:
    int mFd;
};

Result<MeshSize> plySize(int fd, MeshSize size, const std::string& path) {
    const std::vector<char> head = readAt(fd, 0, 64 << 10);
    Result<PlyCounts> counts = parsePlyCounts(head, path);
    if (!counts) return counts.error();
    size.vertices = counts->vertices;
    size.triangles = counts->faces;
    if (counts->firstFaceOffset > 0) {
        const std::vector<char> sides = readAt(fd, counts->firstFaceOffset, 1);
        if (!sides.empty() && uint8_t(sides[0]) >= 3) size.triangles *= uint8_t(sides[0]) - 2;
    }
    size.normals = counts->normals, size.uvs = counts->uvs, size.colors = counts->colors;
    size.exact = true;
    return size;
}

// The JSON of a glTF (the whole file) or GLB (its first chunk).
Result<MeshSize> gltfSize(int fd, MeshSize size, const std::string& path, bool binary) {
    std::vector<char> text;
    if (binary) {
        const std::vector<char> header = readAt(fd, 0, 20);
        uint32_t jsonLength = 0, chunkType = 0;
        if (header.size() == 20) {
            std::memcpy(&jsonLength, header.data() + 12, 4);
            std::memcpy(&chunkType, header.data() + 16, 4);
        }
        if (header.size() < 20 || std::memcmp(header.data(), "glTF", 4) != 0 ||
            chunkType != 0x4E4F534Au || jsonLength > size.fileBytes)
            return inputError(path, "not a GLB file (no glTF header and JSON chunk)");
        text = readAt(fd, 20, jsonLength);
    } else {
        if (size.fileBytes > (256u << 20)) return inputError(path, "glTF JSON larger than 256 MB");
        text = readAt(fd, 0, size_t(size.fileBytes));
    }
    const nlohmann::json json = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
    if (json.is_discarded() || !json.is_object()) return inputError(path, "bad glTF JSON");
    const auto count = [&](const nlohmann::json& index) -> uint64_t {
        if (!index.is_number_unsigned() || !json.contains("accessors")) return 0;
        const nlohmann::json& accessors = json["accessors"];
        const size_t i = index.get<size_t>();
        if (!accessors.is_array() || i >= accessors.size()) return 0;
        return accessors[i].value("count", uint64_t(0));
    };
    for (const nlohmann::json& mesh : json.value("meshes", nlohmann::json::array()))
        for (const nlohmann::json& primitive : mesh.value("primitives", nlohmann::json::array())) {
            if (!primitive.is_object() || primitive.value("mode", 4) != 4) continue;
            const nlohmann::json attributes = primitive.value("attributes", nlohmann::json());
            if (!attributes.is_object() || !attributes.contains("POSITION")) continue;
            const uint64_t vertices = count(attributes["POSITION"]);
            size.vertices += vertices;
            size.triangles +=
                (primitive.contains("indices") ? count(primitive["indices"]) : vertices) / 3;
            size.normals |= attributes.contains("NORMAL");
            size.uvs |= attributes.contains("TEXCOORD_0");
            size.colors |= attributes.contains("COLOR_0");
        }
    size.exact = true;
    return size;
}

// Counts in windows spread over the file, scaled by its size over the bytes seen.
MeshSize objSize(int fd, MeshSize size) {
    constexpr int kWindows = 16;
    constexpr size_t kWindow = 64 << 10;
    uint64_t seen = 0, positions = 0, uvs = 0, normals = 0, triangles = 0;
    for (int w = 0; w < kWindows; ++w) {
        const uint64_t start = size.fileBytes > kWindow
                                   ? (size.fileBytes - kWindow) * uint64_t(w) / (kWindows - 1)
                                   : 0;
        const std::vector<char> bytes = readAt(fd, start, kWindow);
        const char* p = bytes.data();
        const char* end = p + bytes.size();
        if (start > 0) { // from the first whole line
            p = std::find(p, end, '\n');
            if (p != end) ++p;
        }
        const char* first = p;
        const char* lastLineEnd = p;
        while (p < end) {
            const char* eol = std::find(p, end, '\n');
            if (eol == end) break; // a partial last line is not counted
            if (eol - p > 2 && p[0] == 'v' && p[1] == ' ')
                ++positions;
            else if (eol - p > 3 && p[0] == 'v' && p[1] == 't' && p[2] == ' ')
                ++uvs;
            else if (eol - p > 3 && p[0] == 'v' && p[1] == 'n' && p[2] == ' ')
                ++normals;
            else if (eol - p > 2 && p[0] == 'f' && p[1] == ' ') {
                int corners = 0;
                bool inWord = false;
                for (const char* c = p + 1; c < eol; ++c) {
                    const bool space = *c == ' ' || *c == '\t' || *c == '\r';
                    corners += !space && !inWord;
                    inWord = !space;
                }
                triangles += corners >= 3 ? uint64_t(corners - 2) : 0;
            }
            p = lastLineEnd = eol + 1;
        }
        seen += uint64_t(lastLineEnd - first);
        if (size.fileBytes <= kWindow) break;
    }
    const double scale = seen > 0 ? double(size.fileBytes) / double(seen) : 0;
    size.vertices = uint64_t(double(std::max({positions, uvs, normals})) * scale);
    size.triangles = uint64_t(double(triangles) * scale);
    size.normals = normals > 0, size.uvs = uvs > 0;
    size.exact = size.fileBytes <= kWindow;
    return size;
}

} // namespace

Result<MeshSize> peekMeshSize(const std::string& path) {
    MESO_TRY(checkReadableFile(path));
    File file(path);
    if (file.fd() < 0) return inputError(path, "cannot open the file");
    MeshSize size;
    size.fileBytes = uint64_t(::lseek(file.fd(), 0, SEEK_END));
    const std::string ext = lowerExtension(path);
    if (ext == ".ply") return plySize(file.fd(), size, path);
    if (ext == ".glb") return gltfSize(file.fd(), size, path, true);
    if (ext == ".gltf") return gltfSize(file.fd(), size, path, false);
    if (ext == ".obj") return objSize(file.fd(), size);
    if (ext == ".stl") {
        const std::vector<char> header = readAt(file.fd(), 0, 84);
        uint32_t count = 0;
        if (header.size() == 84) std::memcpy(&count, header.data() + 80, 4);
        if (header.size() == 84 && 84 + 50 * uint64_t(count) == size.fileBytes) {
            size.triangles = count, size.vertices = count / 2 + 2, size.exact = true;
            return size;
        }
        size.triangles = size.fileBytes / 250; // ascii: about 250 bytes a facet
        size.vertices = size.triangles / 2 + 2;
        return size;
    }
    size.triangles = size.fileBytes / 30;
    size.vertices = size.triangles / 2 + 2;
    return size;
}

} // namespace meso
