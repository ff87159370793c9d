// The baker's benchmark. Two jobs:
//   bench_bake make-pair DIR   writes DIR/high.obj (~500k triangles, a sphere with small
//                              displaced bumps) and DIR/low.obj (~4k triangles, the smooth
//                              sphere as a cube-sphere whose six faces are six UV islands)
//   bench_bake rays DIR [SIZE] [SAMPLES]
//                              in one run: the baker's ray stage (bakeMaps) and a bare Embree
//                              loop (rtcIntersect16 packets of the same rays, same scene, same
//                              threads), one aligned line each with the ratio to the bare loop
//   bench_bake compare-normals A B
//                              angles between two tangent-space normal maps where A is not black
// bench/bake.sh times whole `meso bake` runs (and Blender's, where installed) on the pair.
#include <meso/bake/baker.h>
#include <meso/bake/cage.h>
#include <meso/bake/ray_scene.h>
#include <meso/core/parallel.h>
#include <meso/io/image_io.h>
#include <meso/io/mesh_io.h>
#include <meso/tangent/tangent_space.h>

#include <embree3/rtcore.h>
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

using namespace meso;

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

// Small bumps of amplitude `amplitude` (mesh units) on the unit sphere.
float bumps(glm::vec3 p, float amplitude) {
    return amplitude * (std::sin(37 * p.x) * std::sin(41 * p.y) * std::sin(43 * p.z) +
                        0.5f * std::sin(90 * p.x + 3 * p.y) * std::cos(80 * p.z));
}

// A cube-sphere with n × n quads per face. withUvs: each face is an island in a 3 × 2 atlas.
void writeCubeSphere(const std::string& path, int n, bool withUvs, float amplitude) {
    std::string text =
        fmt::format("# meso bake benchmark: cube-sphere, {} quads per face\n", n * n);
    text.reserve(size_t(n + 1) * size_t(n + 1) * 6 * 64);
    for (int face = 0; face < 6; ++face)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) {
                const float s = -1.0f + 2.0f * float(i) / float(n);
                const float t = -1.0f + 2.0f * float(j) / float(n);
                glm::vec3 p = cubeSpherePoint(face, s, t);
                p *= 1.0f + bumps(p, amplitude);
                text += fmt::format("v {:.7f} {:.7f} {:.7f}\n", p.x, p.y, p.z);
                if (withUvs) {
                    const float margin = 0.03f;
                    const float cellW = 1.0f / 3.0f, cellH = 0.5f;
                    const float u =
                        (float(face % 3) + margin + (1 - 2 * margin) * (s + 1) / 2) * cellW;
                    const float v =
                        (float(face / 3) + margin + (1 - 2 * margin) * (t + 1) / 2) * cellH;
                    text += fmt::format("vt {:.7f} {:.7f}\n", u, v);
                }
            }
    const int perFace = (n + 1) * (n + 1);
    for (int face = 0; face < 6; ++face)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const int a = face * perFace + j * (n + 1) + i + 1; // OBJ is 1-based
                const int b = a + 1, c = a + n + 2, d = a + n + 1;
                if (withUvs)
                    text += fmt::format("f {0}/{0} {1}/{1} {2}/{2}\nf {0}/{0} {2}/{2} {3}/{3}\n", a,
                                        b, c, d);
                else
                    text += fmt::format("f {} {} {}\nf {} {} {}\n", a, b, c, a, c, d);
            }
    std::ofstream(path, std::ios::binary) << text;
}

double seconds(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int makePair(const std::string& dir) {
    std::filesystem::create_directories(dir);
    writeCubeSphere(dir + "/high.obj", 204, false, 0.004f); // 6 · 204² · 2 = 499,392 triangles
    writeCubeSphere(dir + "/low.obj", 18, true, 0.0f);      // 6 · 18² · 2 = 3,888 triangles
    std::printf("wrote %s/high.obj (499392 triangles) and %s/low.obj (3888 triangles)\n",
                dir.c_str(), dir.c_str());
    return 0;
}

int rays(const std::string& dir, int size, int samples) {
    Result<Mesh> lowRead = readMesh(dir + "/low.obj");
    Result<Mesh> high = readMesh(dir + "/high.obj");
    if (!lowRead || !high) {
        std::fprintf(stderr, "error: run `bench_bake make-pair %s` first\n", dir.c_str());
        return 3;
    }
    Result<Mesh> low = withTangents(*lowRead, TangentMethod::kMikkTSpace);
    Result<RayScene> scene = RayScene::build(*high, dir + "/high.obj");
    if (!low || !scene) return 3;
    const CageCorners cage = extrudedCage(*lowRead, 0.02f);
    BakeOptions options;
    options.width = options.height = size;
    options.samplesPerTexel = samples;
    options.maps = {BakeMap::kNormal};

    auto start = std::chrono::steady_clock::now();
    const BakeOutput baked = bakeMaps(*low, cage, *scene, options);
    const double bakeSeconds = seconds(start);
    start = std::chrono::steady_clock::now();
    const BakeOutput again = bakeMaps(*low, cage, *scene, options);
    const double againSeconds = seconds(start);

    const std::vector<BakeRay> all = bakeRays(*low, cage, options);
    RTCScene native = static_cast<RTCScene>(scene->nativeScene());
    std::atomic<uint64_t> hits{0};
    start = std::chrono::steady_clock::now();
    parallelFor((all.size() + 15) / 16, 64, [&](size_t begin, size_t end) {
        uint64_t localHits = 0;
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        for (size_t p = begin; p < end; ++p) {
            alignas(64) RTCRayHit16 packet;
            alignas(64) int valid[16];
            for (int i = 0; i < 16; ++i) {
                const size_t r = 16 * p + size_t(i);
                const BakeRay& ray = all[r < all.size() ? r : 0];
                valid[i] = r < all.size() ? -1 : 0;
                packet.ray.org_x[i] = ray.origin.x, packet.ray.org_y[i] = ray.origin.y;
                packet.ray.org_z[i] = ray.origin.z, packet.ray.dir_x[i] = ray.direction.x;
                packet.ray.dir_y[i] = ray.direction.y, packet.ray.dir_z[i] = ray.direction.z;
                packet.ray.tnear[i] = ray.tNear, packet.ray.tfar[i] = ray.tFar;
                packet.ray.time[i] = 0, packet.ray.mask[i] = ~0u, packet.ray.flags[i] = 0;
                packet.ray.id[i] = unsigned(i);
                packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
            }
            rtcIntersect16(valid, native, &context, &packet);
            for (int i = 0; i < 16; ++i)
                localHits += valid[i] && packet.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
        }
        hits += localHits;
    });
    const double bareSeconds = seconds(start);
    const double n = double(all.size());
    std::printf("%-28s %6s %10s %10s %12s %8s\n", "case", "size", "rays", "seconds", "Mrays/s",
                "ratio");
    std::printf("%-28s %6d %10.0f %10.3f %12.2f %8.2f\n", "bare embree rtcIntersect16", size, n,
                bareSeconds, n / bareSeconds * 1e-6, 1.0);
    std::printf("%-28s %6d %10.0f %10.3f %12.2f %8.2f\n",
                fmt::format("baker ray stage {} spp", samples).c_str(), size,
                double(baked.stats.rays), bakeSeconds,
                double(baked.stats.rays) / bakeSeconds * 1e-6, bakeSeconds / bareSeconds);
    std::printf("%-28s %6d %10.0f %10.3f %12.2f %8.2f\n",
                fmt::format("baker again {} spp", samples).c_str(), size, double(again.stats.rays),
                againSeconds, double(again.stats.rays) / againSeconds * 1e-6,
                againSeconds / bareSeconds);
    if (hits.load() != baked.stats.hits)
        std::printf("warning: hit counts differ (bare %llu, baker %llu)\n",
                    (unsigned long long)hits.load(), (unsigned long long)baked.stats.hits);
    return 0;
}

// Angles between two tangent-space normal maps over the texels where A is not black (bake A
// with --padding 0): median, 99th percentile and mean in degrees.
int compareNormals(const std::string& a, const std::string& b) {
    Result<LoadedImage> ia = readImage(a), ib = readImage(b);
    if (!ia || !ib || ia->image.width() != ib->image.width() ||
        ia->image.height() != ib->image.height()) {
        std::fprintf(stderr, "error: cannot compare '%s' and '%s'\n", a.c_str(), b.c_str());
        return 3;
    }
    std::vector<float> angles;
    const Image &A = ia->image, &B = ib->image;
    for (int y = 0; y < A.height(); ++y)
        for (int x = 0; x < A.width(); ++x) {
            const float* p = A.pixel(x, y);
            const float* q = B.pixel(x, y);
            if (p[0] == 0 && p[1] == 0 && p[2] == 0) continue;
            const glm::vec3 na = glm::normalize(glm::vec3(p[0], p[1], p[2]) * 2.0f - 1.0f);
            const glm::vec3 nb = glm::normalize(glm::vec3(q[0], q[1], q[2]) * 2.0f - 1.0f);
            angles.push_back(std::acos(std::clamp(glm::dot(na, nb), -1.0f, 1.0f)) * 57.29578f);
        }
    std::sort(angles.begin(), angles.end());
    double sum = 0;
    for (float v : angles) sum += v;
    std::printf("%zu texels: median %.3f°, 99%% %.3f°, mean %.3f°\n", angles.size(),
                angles[angles.size() / 2], angles[size_t(0.99 * double(angles.size() - 1))],
                sum / double(angles.size()));
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    const std::string job = argc > 1 ? argv[1] : "";
    const std::string dir = argc > 2 ? argv[2] : "build/bench_bake";
    if (job == "make-pair") return makePair(dir);
    if (job == "compare-normals" && argc > 3) return compareNormals(argv[2], argv[3]);
    if (job == "rays")
        return rays(dir, argc > 3 ? std::atoi(argv[3]) : 2048, argc > 4 ? std::atoi(argv[4]) : 1);
    std::fprintf(stderr, "usage: bench_bake make-pair DIR | rays DIR [SIZE] [SAMPLES] | "
                         "compare-normals A.png B.png\n");
    return 2;
}
