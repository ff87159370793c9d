// Mesh import speed: a generated one-million-triangle OBJ (about 100 MB, positions, UVs and
// normals) and the same mesh as binary PLY and GLB, each read end to end into meso's Mesh by
// meso's own readers, by tinyobjloader (the OBJ path meso had before its own reader: the
// baseline) and by Assimp. Each read runs in a fresh child process (this program run again with
// --child) so that its peak memory is its own and its thread pool is whole: a forked copy of a
// process that has used TBB keeps none of its worker threads and would read on one core. Prints one
// aligned line per case with its ratio to the tinyobjloader read of the OBJ.
//
//   ./build/bin/bench_mesh_load [triangles=1000000] [repeats=3]
#include <meso/io/mesh/assimp_reader.h>
#include <meso/io/mesh/gltf_reader.h>
#include <meso/io/mesh/gltf_writer.h>
#include <meso/io/mesh/mesh_io.h>
#include <meso/io/mesh/obj_reader.h>
#include <meso/io/mesh/ply_reader.h>
#include <meso_support/io/tinyobj_reader.h>

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

std::string makeObj(size_t triangles) {
    const int side = int(std::ceil(std::sqrt(double(triangles) / 2.0)));
    const std::string path =
        (std::filesystem::temp_directory_path() / fmt::format("meso-bench-{}.obj", side)).string();
    if (std::filesystem::exists(path)) return path;
    std::FILE* f = std::fopen((path + ".part").c_str(), "w");
    for (int y = 0; y <= side; ++y)
        for (int x = 0; x <= side; ++x) {
            const float u = float(x) / float(side), v = float(y) / float(side);
            const float h = 0.02f * std::sin(40 * u) * std::cos(37 * v);
            std::fprintf(f, "v %.6f %.6f %.6f\nvt %.6f %.6f\nvn %.6f %.6f %.6f\n", u, v, h, u, v,
                         -0.8f * std::cos(40 * u) * std::cos(37 * v) * 0.02f, 0.0f, 1.0f);
        }
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
            const int a = y * (side + 1) + x + 1, b = a + 1, c = a + side + 2, d = a + side + 1;
            std::fprintf(f, "f %d/%d/%d %d/%d/%d %d/%d/%d\nf %d/%d/%d %d/%d/%d %d/%d/%d\n", a, a, a,
                         b, b, b, c, c, c, a, a, a, c, c, c, d, d, d);
        }
    std::fclose(f);
    std::filesystem::rename(path + ".part", path);
    return path;
}

// The OBJ's mesh as binary little-endian PLY: x y z nx ny nz s t, triangles as uchar/int lists.
std::string makePly(const meso::Mesh& mesh, const std::string& objPath) {
    const std::string path = std::filesystem::path(objPath).replace_extension(".ply").string();
    if (std::filesystem::exists(path)) return path;
    std::FILE* f = std::fopen((path + ".part").c_str(), "wb");
    std::fprintf(f, "ply\nformat binary_little_endian 1.0\nelement vertex %zu\n",
                 mesh.vertexCount());
    for (const char* p : {"x", "y", "z", "nx", "ny", "nz", "s", "t"})
        std::fprintf(f, "property float %s\n", p);
    std::fprintf(f, "element face %zu\nproperty list uchar int vertex_indices\nend_header\n",
                 mesh.triangleCount());
    for (size_t v = 0; v < mesh.vertexCount(); ++v) {
        const float record[8] = {mesh.positions[v].x, mesh.positions[v].y, mesh.positions[v].z,
                                 mesh.normals[v].x,   mesh.normals[v].y,   mesh.normals[v].z,
                                 mesh.uvSets[0][v].x, mesh.uvSets[0][v].y};
        std::fwrite(record, sizeof record, 1, f);
    }
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const unsigned char three = 3;
        std::fwrite(&three, 1, 1, f);
        std::fwrite(&mesh.indices[3 * t], 4, 3, f);
    }
    std::fclose(f);
    std::filesystem::rename(path + ".part", path);
    return path;
}

std::string makeGlb(const meso::Mesh& mesh, const std::string& objPath) {
    const std::string path = std::filesystem::path(objPath).replace_extension(".glb").string();
    if (!std::filesystem::exists(path)) (void)meso::writeGltf(path, mesh);
    return path;
}

struct Measurement {
    double seconds = 0;
    double peakMiB = 0;
    double cpuSeconds =
        0; // user + system time of the child: robust when other work shares the cores
    size_t triangles = 0;
};

using Reader = std::function<meso::Result<meso::Mesh>(const std::string&)>;

// The child's side: one load, its time and triangle count written to file descriptor `fd`.
int runChild(const Reader& reader, const std::string& path, int fd) {
    const auto start = std::chrono::steady_clock::now();
    meso::Result<meso::Mesh> mesh = reader(path);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const Measurement m{seconds, 0, 0, mesh.ok() ? mesh->triangleCount() : 0};
    (void)!write(fd, &m, sizeof m);
    return mesh.ok() ? 0 : 1;
}

// Runs case `index` in a child (`self --child INDEX PATH FD`); the parent reads the child's
// peak resident memory and CPU time from wait4.
Measurement measure(const std::string& self, size_t index, const std::string& path) {
    int fds[2];
    if (pipe(fds) != 0) return {};
    std::fflush(stdout); // the child must not print the parent's buffered lines again
    const pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        const std::string indexArg = std::to_string(index), fdArg = std::to_string(fds[1]);
        execl(self.c_str(), self.c_str(), "--child", indexArg.c_str(), path.c_str(), fdArg.c_str(),
              static_cast<char*>(nullptr));
        _exit(127);
    }
    close(fds[1]);
    Measurement m;
    (void)!read(fds[0], &m, sizeof m);
    close(fds[0]);
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    m.peakMiB = double(usage.ru_maxrss) / 1024.0;
    m.cpuSeconds = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                   1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    return m;
}

} // namespace

int main(int argc, char** argv) {
    struct Case {
        const char* name;
        Reader reader;
    };
    const Case cases[] = {
        {"obj via tinyobjloader (old)", meso::readObjTinyObj},
        {"obj via meso", meso::readObj},
        {"obj via Assimp", meso::readMeshAssimp},
        {"ply binary via meso", meso::readPly},
        {"ply binary via Assimp", meso::readMeshAssimp},
        {"glb via meso", meso::readGltf},
        {"glb via Assimp", meso::readMeshAssimp},
        {"glb via Assimp, isolated",
         [](const std::string& p) { return meso::readMeshAssimpIsolated(p); }},
    };
    if (argc == 5 && std::string(argv[1]) == "--child")
        return runChild(cases[std::stoul(argv[2])].reader, argv[3], std::stoi(argv[4]));
    const size_t triangles = argc > 1 ? std::stoul(argv[1]) : 1000000;
    const int repeats = argc > 2 ? std::stoi(argv[2]) : 3;
    const std::string obj = makeObj(triangles);
    meso::Result<meso::Mesh> mesh = meso::readObj(obj);
    if (!mesh) {
        std::fprintf(stderr, "error: %s\n", mesh.error().message().c_str());
        return 1;
    }
    const std::string ply = makePly(*mesh, obj), glb = makeGlb(*mesh, obj);
    const std::string paths[] = {obj, obj, obj, ply, ply, glb, glb, glb};
    const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    std::printf("mesh_load: %zu triangles, best of %d, cores %ld, load %.2f\n",
                mesh->triangleCount(), repeats, sysconf(_SC_NPROCESSORS_ONLN), [] {
                    double load[1] = {0};
                    return getloadavg(load, 1) == 1 ? load[0] : 0.0;
                }());
    std::printf("%-28s %8s %9s %9s %9s %9s %8s %8s\n", "case", "MB", "tris", "s", "cpu s", "MB/s",
                "peak MiB", "ratio");
    double baseline = 0;
    for (size_t i = 0; i < std::size(cases); ++i) {
        const Case& c = cases[i];
        Measurement best;
        for (int r = 0; r < repeats; ++r) {
            const Measurement m = measure(self, i, paths[i]);
            if (r == 0 || m.seconds < best.seconds) best = m;
        }
        if (baseline == 0) baseline = best.seconds;
        const double mb = double(std::filesystem::file_size(paths[i])) / 1e6;
        std::printf("%-28s %8.1f %9zu %9.3f %9.3f %9.1f %8.0f %7.2fx\n", c.name, mb, best.triangles,
                    best.seconds, best.cpuSeconds, mb / best.seconds, best.peakMiB,
                    best.seconds / baseline);
    }
    return 0;
}
