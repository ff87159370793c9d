// Sculpt-sized highs for the baker's memory and speed table (bench/sculpt.sh runs it).
//
//   bench_sculpt make DIR TRIANGLES [ply|obj|glb|both|all]
//       writes DIR/high_<TRIANGLES>.ply (binary little-endian: float x y z, faces as uchar/int
//       lists), DIR/high_<TRIANGLES>.obj (v and f lines) and/or DIR/high_<TRIANGLES>.glb (one
//       primitive: float3 POSITION and uint32 indices; "both" is PLY and OBJ, "all" all three),
//       and DIR/low.obj once: the
//       smooth cube-sphere of 3,888 triangles with six UV islands in a 3 × 2 atlas. The high is
//       the same cube-sphere subdivided to at least TRIANGLES triangles (12·n² for n quads per
//       face side) and displaced by a sculpt-like mix of broad lumps and fine ridges (radius
//       1 ± 0.03 mesh units). Written as a stream through a small buffer: generating a
//       100-million-triangle high takes a few megabytes of memory, not the mesh's gigabytes.
//
//   bench_sculpt read FILE [REPEATS=3]
//       reads FILE into meso's Mesh (io/mesh/mesh_io.h) REPEATS times in this process and prints
//       one line per read: the file's MB, triangles, wall and CPU seconds from open to the finished
//       Mesh, and MB of file per wall second. The page cache is warm after the first read.
//
// Positions are one grid per cube face (the seams repeat their vertices with the same
// coordinates, so the watertight ray test sees closed edges), about half a vertex per triangle
// as in a subdivided sculpt.
#include <meso/io/mesh/mesh_io.h>

#include <fmt/format.h>

#include <glm/glm.hpp>

#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace {

// Point (s, t) in [-1, 1]² of cube face f, on the unit sphere.
glm::vec3 cubeSpherePoint(int face, float s, float t) {
    glm::vec3 p;
    switch (face) {
    case 0: p = {1, t, -s}; break;
    case 1: p = {-1, t, s}; break;
    case 2: p = {s, 1, -t}; break;
    case 3: p = {s, -1, t}; break;
    case 4: p = {s, t, 1}; break;
    default: p = {-s, t, -1}; break;
    }
    return glm::normalize(p);
}

// Radial displacement of the unit sphere's point p: lumps a few across plus fine ridges.
float sculpt(glm::vec3 p) {
    const float lumps = 0.02f * std::sin(5 * p.x + 1) * std::sin(6 * p.y + 2) * std::sin(7 * p.z);
    const float ridges = 0.006f * std::sin(60 * p.x + 20 * p.y) * std::cos(70 * p.z - 10 * p.x);
    const float pores = 0.002f * std::sin(300 * p.x) * std::sin(310 * p.y) * std::sin(290 * p.z);
    return lumps + ridges + pores;
}

// A buffered binary / text writer: flushes every 8 MiB.
class Writer {
public:
    explicit Writer(const std::string& path) : mFile(std::fopen(path.c_str(), "wb")) {
        if (!mFile) {
            std::fprintf(stderr, "error: cannot write '%s'\n", path.c_str());
            std::exit(4);
        }
        mBuffer.reserve(kFlush + 4096);
    }
    ~Writer() {
        flush();
        std::fclose(mFile);
    }
    void bytes(const void* data, size_t n) {
        const char* c = static_cast<const char*>(data);
        mBuffer.insert(mBuffer.end(), c, c + n);
        if (mBuffer.size() >= kFlush) flush();
    }
    template <typename... Args>
    void text(fmt::format_string<Args...> f, Args&&... args) {
        fmt::format_to(std::back_inserter(mBuffer), f, std::forward<Args>(args)...);
        if (mBuffer.size() >= kFlush) flush();
    }

private:
    static constexpr size_t kFlush = 8u << 20;
    void flush() {
        if (!mBuffer.empty() &&
            std::fwrite(mBuffer.data(), 1, mBuffer.size(), mFile) != mBuffer.size()) {
            std::fprintf(stderr, "error: write failed (disk full?)\n");
            std::exit(4);
        }
        mBuffer.clear();
    }
    std::FILE* mFile;
    std::vector<char> mBuffer;
};

// The high's vertex (face, i, j) of an n × n grid per face.
glm::vec3 highVertex(int face, int i, int j, int n) {
    const float s = -1.0f + 2.0f * float(i) / float(n);
    const float t = -1.0f + 2.0f * float(j) / float(n);
    const glm::vec3 p = cubeSpherePoint(face, s, t);
    return p * (1.0f + sculpt(p));
}

void writeHighPly(const std::string& path, int n) {
    const uint64_t vertices = 6ull * uint64_t(n + 1) * uint64_t(n + 1);
    const uint64_t triangles = 12ull * uint64_t(n) * uint64_t(n);
    Writer w(path);
    w.text("ply\nformat binary_little_endian 1.0\ncomment meso bench_sculpt, {} quads per face "
           "side\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\n"
           "element face {}\nproperty list uchar int vertex_indices\nend_header\n",
           n, vertices, triangles);
    for (int face = 0; face < 6; ++face)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) {
                const glm::vec3 p = highVertex(face, i, j, n);
                w.bytes(&p, 12);
            }
    const uint32_t perFace = uint32_t(n + 1) * uint32_t(n + 1);
    for (int face = 0; face < 6; ++face)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const uint32_t a =
                    uint32_t(face) * perFace + uint32_t(j) * uint32_t(n + 1) + uint32_t(i);
                const uint32_t b = a + 1, c = a + uint32_t(n) + 2, d = a + uint32_t(n) + 1;
                char record[26];
                const uint32_t t0[3] = {a, b, c}, t1[3] = {a, c, d};
                record[0] = 3;
                std::memcpy(record + 1, t0, 12);
                record[13] = 3;
                std::memcpy(record + 14, t1, 12);
                w.bytes(record, 26);
            }
}

void writeHighObj(const std::string& path, int n) {
    Writer w(path);
    w.text("# meso bench_sculpt, {} quads per face side\n", n);
    for (int face = 0; face < 6; ++face)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) {
                const glm::vec3 p = highVertex(face, i, j, n);
                w.text("v {:.6f} {:.6f} {:.6f}\n", p.x, p.y, p.z);
            }
    const uint64_t perFace = uint64_t(n + 1) * uint64_t(n + 1);
    for (int face = 0; face < 6; ++face)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const uint64_t a = uint64_t(face) * perFace + uint64_t(j) * uint64_t(n + 1) +
                                   uint64_t(i) + 1; // OBJ is 1-based
                const uint64_t b = a + 1, c = a + uint64_t(n) + 2, d = a + uint64_t(n) + 1;
                w.text("f {} {} {}\nf {} {} {}\n", a, b, c, a, c, d);
            }
}

// The high as a GLB: one node, one mesh, one primitive of float3 positions and uint32 indices
// in one BIN chunk (positions, then indices), written in the same streaming order.
void writeHighGlb(const std::string& path, int n) {
    const uint64_t vertices = 6ull * uint64_t(n + 1) * uint64_t(n + 1);
    const uint64_t triangles = 12ull * uint64_t(n) * uint64_t(n);
    const uint64_t positionBytes = 12 * vertices, indexBytes = 12 * triangles;
    const uint64_t binBytes = positionBytes + indexBytes;
    // The sculpt's radius stays within 1 ± 0.03: bounds that hold every position.
    std::string json = fmt::format(
        R"({{"asset":{{"version":"2.0","generator":"meso bench_sculpt"}},"scene":0,)"
        R"("scenes":[{{"nodes":[0]}}],"nodes":[{{"mesh":0}}],)"
        R"("meshes":[{{"primitives":[{{"attributes":{{"POSITION":0}},"indices":1}}]}}],)"
        R"("accessors":[{{"bufferView":0,"componentType":5126,"count":{},"type":"VEC3",)"
        R"("min":[-1.04,-1.04,-1.04],"max":[1.04,1.04,1.04]}},)"
        R"({{"bufferView":1,"componentType":5125,"count":{},"type":"SCALAR"}}],)"
        R"("bufferViews":[{{"buffer":0,"byteOffset":0,"byteLength":{}}},)"
        R"({{"buffer":0,"byteOffset":{},"byteLength":{}}}],"buffers":[{{"byteLength":{}}}]}})",
        vertices, 3 * triangles, positionBytes, positionBytes, indexBytes, binBytes);
    json.resize((json.size() + 3) & ~size_t(3), ' ');
    if (12 + 8 + json.size() + 8 + binBytes > 0xFFFFFFFFull) {
        std::fprintf(stderr, "error: a GLB holds at most 4 GiB\n");
        std::exit(2);
    }
    Writer w(path);
    const auto u32 = [&](uint64_t v) {
        const uint32_t x = uint32_t(v);
        w.bytes(&x, 4);
    };
    u32(0x46546C67u), u32(2), u32(12 + 8 + json.size() + 8 + binBytes);
    u32(json.size()), u32(0x4E4F534Au);
    w.bytes(json.data(), json.size());
    u32(binBytes), u32(0x004E4942u);
    for (int face = 0; face < 6; ++face)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) {
                const glm::vec3 p = highVertex(face, i, j, n);
                w.bytes(&p, 12);
            }
    const uint32_t perFace = uint32_t(n + 1) * uint32_t(n + 1);
    for (int face = 0; face < 6; ++face)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const uint32_t a =
                    uint32_t(face) * perFace + uint32_t(j) * uint32_t(n + 1) + uint32_t(i);
                const uint32_t b = a + 1, c = a + uint32_t(n) + 2, d = a + uint32_t(n) + 1;
                const uint32_t both[6] = {a, b, c, a, c, d};
                w.bytes(both, 24);
            }
}

// CPU seconds of this process so far (all threads).
double cpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

int readMeshes(const std::string& path, int repeats) {
    const double megabytes = double(std::filesystem::file_size(path)) / 1e6;
    std::printf("%-40s %9s %11s %8s %8s %8s\n", "file", "MB", "triangles", "wall_s", "cpu_s",
                "MB/s");
    for (int r = 0; r < repeats; ++r) {
        const double cpu0 = cpuSeconds();
        const auto t0 = std::chrono::steady_clock::now();
        meso::Result<meso::Mesh> mesh = meso::readMesh(path);
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double cpu = cpuSeconds() - cpu0;
        if (!mesh) {
            std::fprintf(stderr, "error: %s\n", mesh.error().message().c_str());
            return 1;
        }
        std::printf("%-40s %9.1f %11zu %8.3f %8.3f %8.0f\n",
                    std::filesystem::path(path).filename().c_str(), megabytes,
                    mesh->triangleCount(), wall, cpu, megabytes / wall);
        std::fflush(stdout);
    }
    return 0;
}

// The smooth cube-sphere, n = 18 quads per face side (3,888 triangles), one UV island a face.
void writeLow(const std::string& path) {
    const int n = 18;
    Writer w(path);
    w.text("# meso bench_sculpt low: cube-sphere, {} quads per face\n", n * n);
    for (int face = 0; face < 6; ++face)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) {
                const float s = -1.0f + 2.0f * float(i) / float(n);
                const float t = -1.0f + 2.0f * float(j) / float(n);
                const glm::vec3 p = cubeSpherePoint(face, s, t);
                const float margin = 0.03f, cellW = 1.0f / 3.0f, cellH = 0.5f;
                const float u = (float(face % 3) + margin + (1 - 2 * margin) * (s + 1) / 2) * cellW;
                const float v = (float(face / 3) + margin + (1 - 2 * margin) * (t + 1) / 2) * cellH;
                w.text("v {:.7f} {:.7f} {:.7f}\nvt {:.7f} {:.7f}\n", p.x, p.y, p.z, u, v);
            }
    const int perFace = (n + 1) * (n + 1);
    for (int face = 0; face < 6; ++face)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const int a = face * perFace + j * (n + 1) + i + 1;
                const int b = a + 1, c = a + n + 2, d = a + n + 1;
                w.text("f {0}/{0} {1}/{1} {2}/{2}\nf {0}/{0} {2}/{2} {3}/{3}\n", a, b, c, d);
            }
}

} // namespace

int main(int argc, char** argv) {
    if (argc >= 3 && std::string(argv[1]) == "read")
        return readMeshes(argv[2], argc > 3 ? std::atoi(argv[3]) : 3);
    if (argc < 4 || std::string(argv[1]) != "make") {
        std::fprintf(stderr, "usage: bench_sculpt make DIR TRIANGLES [ply|obj|glb|both|all]\n"
                             "       bench_sculpt read FILE [REPEATS]\n");
        return 2;
    }
    const std::string dir = argv[2];
    const double wanted = std::atof(argv[3]);
    const std::string kind = argc > 4 ? argv[4] : "ply";
    if (!(wanted >= 12) || wanted > 4e9 ||
        (kind != "ply" && kind != "obj" && kind != "glb" && kind != "both" && kind != "all")) {
        std::fprintf(stderr, "usage: bench_sculpt make DIR TRIANGLES [ply|obj|glb|both|all]\n");
        return 2;
    }
    std::filesystem::create_directories(dir);
    const int n = int(std::ceil(std::sqrt(wanted / 12.0)));
    const std::string stem = fmt::format("{}/high_{}", dir, argv[3]);
    if (kind == "ply" || kind == "both" || kind == "all") writeHighPly(stem + ".ply", n);
    if (kind == "obj" || kind == "both" || kind == "all") writeHighObj(stem + ".obj", n);
    if (kind == "glb" || kind == "all") writeHighGlb(stem + ".glb", n);
    if (!std::filesystem::exists(dir + "/low.obj")) writeLow(dir + "/low.obj");
    std::printf("%s: %llu triangles, %llu vertices\n", stem.c_str(),
                static_cast<unsigned long long>(12ull * uint64_t(n) * uint64_t(n)),
                static_cast<unsigned long long>(6ull * uint64_t(n + 1) * uint64_t(n + 1)));
    return 0;
}
