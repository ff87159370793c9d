// Mesh import speed: a generated one-million-triangle OBJ (about 100 MB, positions, UVs and
// normals) read end to end into meso's Mesh through tinyobjloader (meso's OBJ path) and through
// Assimp (the path every other format takes), each in a child process so that its peak memory is
// its own. Prints one line per path with the ratio to the tinyobjloader path.
//
//   ./build/bin/bench_mesh_load [triangles=1000000] [repeats=3]
#include <meso/io/mesh_io.h>

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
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

struct Measurement {
    double seconds = 0;
    double peakMiB = 0;
    double cpuSeconds =
        0; // user + system time of the child: robust when other work shares the cores
    size_t triangles = 0;
};

// Runs one load in a forked child; the child reports its time and triangle count through a pipe,
// the parent reads the child's peak resident memory from wait4.
Measurement measure(bool assimp, const std::string& path) {
    int fds[2];
    if (pipe(fds) != 0) return {};
    const pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        const auto start = std::chrono::steady_clock::now();
        meso::Result<meso::Mesh> mesh =
            assimp ? meso::readMeshAssimp(path) : meso::readObjTinyObj(path);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const Measurement m{seconds, 0, 0, mesh.ok() ? mesh->triangleCount() : 0};
        (void)!write(fds[1], &m, sizeof m);
        _exit(mesh.ok() ? 0 : 1);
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
    const size_t triangles = argc > 1 ? std::stoul(argv[1]) : 1000000;
    const int repeats = argc > 2 ? std::stoi(argv[2]) : 3;
    const std::string path = makeObj(triangles);
    const double mb = double(std::filesystem::file_size(path)) / 1e6;
    std::printf("mesh_load: %s (%.1f MB), best of %d, cores %ld\n", path.c_str(), mb, repeats,
                sysconf(_SC_NPROCESSORS_ONLN));
    Measurement best[2];
    for (int which = 0; which < 2; ++which)
        for (int r = 0; r < repeats; ++r) {
            const Measurement m = measure(which == 1, path);
            if (r == 0 || m.seconds < best[which].seconds) best[which] = m;
        }
    const char* names[2] = {"obj via tinyobjloader (meso)", "obj via Assimp"};
    for (int which = 0; which < 2; ++which)
        std::printf("%-30s %9zu tris %8.3f s (cpu %6.3f s) %7.1f MB/s  peak %6.0f MiB  "
                    "ratio %.2fx\n",
                    names[which], best[which].triangles, best[which].seconds,
                    best[which].cpuSeconds, mb / best[which].seconds, best[which].peakMiB,
                    best[which].seconds / best[0].seconds);
    return best[0].triangles > 0 ? 0 : 1;
}
