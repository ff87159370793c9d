#include <meso/io/mesh/stl_reader.h>

#include <meso/core/parallel.h>
#include <meso/io/mapped_file.h>
#include <meso/io/text_scan.h>

#include <cmath>
#include <cstring>

namespace meso {

namespace {

constexpr size_t kBinaryHeader = 84, kBinaryFacet = 50;

// A zero facet normal (many exporters write 0 0 0) becomes the facet's own unit normal, so
// that STL stays flat-shaded as it is meant to be.
void repairZeroNormals(Mesh& mesh) {
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        glm::vec3* n = &mesh.normals[3 * t];
        if (n[0] != glm::vec3(0.0f)) continue;
        const glm::vec3* p = &mesh.positions[3 * t];
        const glm::vec3 c = glm::cross(p[1] - p[0], p[2] - p[0]);
        const float length = glm::length(c);
        n[0] = n[1] = n[2] = length > 0.0f ? c / length : glm::vec3(0.0f, 0.0f, 1.0f);
    }
}

Result<Mesh> parseBinary(std::span<const char> bytes, size_t facets, const std::string& path) {
    if (facets == 0) return inputError(path, "mesh has no triangles");
    Mesh mesh;
    mesh.positions.resize(3 * facets);
    mesh.normals.resize(3 * facets);
    mesh.indices.resize(3 * facets);
    parallelFor(facets, 1 << 14, [&](size_t begin, size_t end) {
        for (size_t f = begin; f < end; ++f) {
            // Little-endian float32 normal, then three vertices; two attribute bytes ignored.
            float v[12];
            std::memcpy(v, bytes.data() + kBinaryHeader + f * kBinaryFacet, sizeof v);
            const glm::vec3 normal(v[0], v[1], v[2]);
            for (size_t k = 0; k < 3; ++k) {
                mesh.positions[3 * f + k] = glm::vec3(v[3 + 3 * k], v[4 + 3 * k], v[5 + 3 * k]);
                mesh.normals[3 * f + k] = normal;
                mesh.indices[3 * f + k] = uint32_t(3 * f + k);
            }
        }
    });
    repairZeroNormals(mesh);
    return mesh;
}

Result<Mesh> parseAscii(std::span<const char> bytes, const std::string& path) {
    TextScanner scan(bytes);
    Mesh mesh;
    glm::vec3 normal(0.0f);
    std::vector<glm::vec3> loop;
    const auto readVector = [&](glm::vec3& out) {
        double v[3];
        for (double& x : v)
            if (!scan.number(x)) return false;
        out = glm::vec3(float(v[0]), float(v[1]), float(v[2]));
        return true;
    };
    bool inLoop = false;
    while (scan.nextLine()) {
        const std::string place = "line " + std::to_string(scan.line());
        const std::string_view keyword = scan.word();
        if (keyword == "facet") {
            if (scan.word() != "normal" || !readVector(normal))
                return inputError(path, "bad facet normal", place);
        } else if (keyword == "outer") {
            inLoop = true;
            loop.clear();
        } else if (keyword == "vertex") {
            glm::vec3 p;
            if (!inLoop || !readVector(p)) return inputError(path, "bad vertex line", place);
            loop.push_back(p);
        } else if (keyword == "endloop") {
            if (!inLoop) return inputError(path, "endloop without a loop", place);
            inLoop = false;
            for (size_t k = 1; k + 1 < loop.size(); ++k)
                for (const size_t corner : {size_t(0), k, k + 1}) {
                    mesh.indices.push_back(uint32_t(mesh.positions.size()));
                    mesh.positions.push_back(loop[corner]);
                    mesh.normals.push_back(normal);
                }
        } else if (keyword != "solid" && keyword != "endfacet" && keyword != "endsolid" &&
                   !keyword.empty()) {
            return inputError(path, "unknown STL statement '" + std::string(keyword) + "'", place);
        }
    }
    if (inLoop) return inputError(path, "truncated STL: a loop is not closed");
    if (mesh.indices.empty()) return inputError(path, "mesh has no triangles");
    repairZeroNormals(mesh);
    return mesh;
}

} // namespace

Result<Mesh> parseStl(std::span<const char> bytes, const std::string& path) {
    Result<Mesh> mesh = inputError(path, "mesh has no triangles");
    uint32_t facets = 0;
    if (bytes.size() >= kBinaryHeader) std::memcpy(&facets, bytes.data() + 80, 4);
    const bool sizeFitsBinary = bytes.size() >= kBinaryHeader &&
                                bytes.size() == kBinaryHeader + size_t(facets) * kBinaryFacet;
    const bool looksAscii = bytes.size() >= 5 && std::memcmp(bytes.data(), "solid", 5) == 0;
    if (sizeFitsBinary)
        mesh = parseBinary(bytes, facets, path);
    else if (looksAscii)
        mesh = parseAscii(bytes, path);
    else if (bytes.size() < kBinaryHeader)
        return inputError(path, "truncated STL: shorter than a binary header");
    else
        return inputError(path, "binary STL size does not match its triangle count",
                          std::to_string(facets) + " triangles need " +
                              std::to_string(kBinaryHeader + size_t(facets) * kBinaryFacet) +
                              " bytes, the file has " + std::to_string(bytes.size()));
    if (!mesh) return mesh;
    MESO_TRY(validateMesh(*mesh, path));
    return mesh;
}

Result<Mesh> readStl(const std::string& path) {
    Result<MappedFile> file = MappedFile::open(path);
    if (!file) return file.error();
    return parseStl(file->bytes(), path);
}

} // namespace meso
