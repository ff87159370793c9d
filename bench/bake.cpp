// The baker's benchmark. Two jobs:
//   bench_bake make-pair DIR   writes DIR/high.obj (~500k triangles, a sphere with small
//                              displaced bumps) and DIR/low.obj (~4k triangles, the smooth
//                              sphere as a cube-sphere whose six faces are six UV islands)
//   bench_bake rays DIR [SIZE] [SAMPLES]
//                              in one run: the baker's ray stage (bakeMaps) and a bare Embree
//                              loop (rtcIntersect16 packets of the same rays, same scene, same
//                              threads), one aligned line each with the ratio to the bare loop
//   bench_bake repeat DIR SIZE SAMPLES N [bake|sampling]
//                              only the ray stage (or texel sampling) N times, for perf record
//   bench_bake groups DIR [SIZE]
//                              the pair cut into 8 named parts (octants of the triangles'
//                              centroids): scene build + ray stage with one scene (--match none)
//                              against one scene per part (--match name), in one run
//   bench_bake secondary DIR [SIZE] [RAYS]
//                              the ray stage of ao + bent-normal and of thickness (RAYS
//                              secondary rays per hit) against a bare Embree loop casting the
//                              same rays (rtcIntersect16 primaries, then rtcOccluded1 /
//                              rtcIntersect1 per secondary ray from arrays made beforehand)
//   bench_bake compare-normals A B
//                              angles between two tangent-space normal maps where A is not black
// bench/bake.sh times whole `meso bake` runs (and Blender's, where installed) on the pair.
#include <meso/bake/bake_groups.h>
#include <meso/bake/baker.h>
#include <meso/bake/cage.h>
#include <meso/bake/low_surface.h>
#include <meso/bake/ray_scene.h>
#include <meso/bake/secondary_rays.h>
#include <meso/bake/texel_sampler.h>
#include <meso/core/parallel.h>
#include <meso/io/image/image_io.h>
#include <meso/io/mesh/mesh_io.h>
#include <meso/tangent/tangent_space.h>

#include <embree3/rtcore.h>
#include <fmt/format.h>

#include <optional>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/resource.h>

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

// CPU seconds (user + system) of the whole process so far: on a loaded machine the work a
// stage does shows here while its wall time depends on what else runs.
double cpuSeconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    auto toSeconds = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
    return toSeconds(usage.ru_utime) + toSeconds(usage.ru_stime);
}

// Wall and CPU seconds of one call, kept as the fastest seen.
struct Timing {
    double wall = 1e30, cpu = 1e30;
    template <class F>
    auto measure(F&& f) {
        const double cpuStart = cpuSeconds();
        const auto start = std::chrono::steady_clock::now();
        auto result = f();
        wall = std::min(wall, seconds(start));
        cpu = std::min(cpu, cpuSeconds() - cpuStart);
        return result;
    }
};

int makePair(const std::string& dir) {
    std::filesystem::create_directories(dir);
    writeCubeSphere(dir + "/high.obj", 204, false, 0.004f); // 6 · 204² · 2 = 499,392 triangles
    writeCubeSphere(dir + "/low.obj", 18, true, 0.0f);      // 6 · 18² · 2 = 3,888 triangles
    std::printf("wrote %s/high.obj (499392 triangles) and %s/low.obj (3888 triangles)\n",
                dir.c_str(), dir.c_str());
    return 0;
}

// The bare Embree loop the baker's ray stage is compared with: the same rays as rtcIntersect16
// packets on the same scene with the same threads, storing each hit's distance and triangle
// into arrays touched beforehand, nothing else. Returns the hit count.
uint64_t bareLoop(const RayScene& scene, const std::vector<BakeRay>& all,
                  std::vector<float>& hitDistance, std::vector<uint32_t>& hitTriangle) {
    RTCScene native = static_cast<RTCScene>(scene.nativeScene());
    std::atomic<uint64_t> hits{0};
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
            for (int i = 0; i < 16; ++i) {
                const size_t r = 16 * p + size_t(i);
                if (!valid[i] || packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
                ++localHits;
                hitDistance[r] = packet.ray.tfar[i];
                hitTriangle[r] = packet.hit.primID[i];
            }
        }
        hits += localHits;
    });
    return hits.load();
}

// Texel sampling of every tile as bakeMaps does it, optionally building each sample's ray too
// (what bakeMaps does before tracing). Returns the sample count.
uint64_t sampleAll(const UvRasterizer& raster, const LowSurface& surface, bool withRays) {
    std::atomic<uint64_t> sampled{0};
    parallelFor(raster.tileCount(), 1, [&](size_t begin, size_t end) {
        thread_local std::vector<TexelSample> tileSamples; // reused, as bakeMaps does
        uint64_t local = 0;
        float sink = 0;
        for (size_t tile = begin; tile < end; ++tile) {
            raster.sampleTile(tile, tileSamples);
            local += tileSamples.size();
            if (withRays)
                for (const TexelSample& s : tileSamples) {
                    float front, cosine;
                    sink += directedSampleRay(surface, s, 0.0f, -1, -1, front, cosine).tFar;
                }
        }
        sampled += local + (sink < 0 ? 1 : 0); // keeps the rays from being optimized away
    });
    return sampled.load();
}

// The benchmark pair as the ray benchmarks use it: the low mesh with MikkTSpace tangents, the
// high mesh's scene and a cage of 0.02; nothing (after one error line) if it is missing.
struct BenchPair {
    Mesh low;
    RayScene scene;
    CageCorners cage;
};

std::optional<BenchPair> loadBenchPair(const std::string& dir) {
    Result<Mesh> lowRead = readMesh(dir + "/low.obj");
    Result<Mesh> high = readMesh(dir + "/high.obj");
    if (!lowRead || !high) {
        std::fprintf(stderr, "error: run `bench_bake make-pair %s` first\n", dir.c_str());
        return std::nullopt;
    }
    Result<Mesh> low = withTangents(*lowRead, TangentMethod::kMikkTSpace);
    Result<RayScene> scene = RayScene::build(*high, dir + "/high.obj");
    if (!low || !scene) return std::nullopt;
    return BenchPair{std::move(*low), std::move(*scene), extrudedCage(*lowRead, 0.02f)};
}

// repeat > 0: runs only the baker's ray stage (or texel sampling alone) that many times.
int rays(const std::string& dir, int size, int samples, int repeat = 0,
         bool repeatSampling = false) {
    std::optional<BenchPair> pair = loadBenchPair(dir);
    if (!pair) return 3;
    const Mesh* low = &pair->low;
    const RayScene* scene = &pair->scene;
    const CageCorners& cage = pair->cage;
    BakeOptions options;
    options.width = options.height = size;
    options.samplesPerTexel = samples;
    options.maps = {BakeMap::kNormal};

    std::vector<glm::vec2> uvs(low->indices.size());
    for (size_t c = 0; c < uvs.size(); ++c) uvs[c] = low->uvSets[0][low->indices[c]];
    const UvRasterizer raster(uvs, size, size, samples);
    const LowSurface surface(*low, cage);
    const std::vector<BakeRay> all = bakeRays(*low, cage, options);
    std::vector<float> hitDistance(all.size(), 0.0f);
    std::vector<uint32_t> hitTriangle(all.size(), 0);

    // Interleaved rounds, the fastest of each kind counts: other processes on a shared machine
    // slow single runs down by different amounts.
    if (repeat > 0) { // one stage only, for `perf record`: no timing, no bare loop
        for (int k = 0; k < repeat; ++k)
            if (repeatSampling)
                sampleAll(raster, surface, false);
            else
                bakeMaps(*low, cage, *scene, options);
        return 0;
    }
    constexpr int kRounds = 3;
    Timing bake, bare, sampling, setup;
    BakeStats stats;
    uint64_t bareHits = 0, sampleCount = 0;
    for (int round = 0; round < kRounds; ++round) {
        stats = bake.measure([&] { return bakeMaps(*low, cage, *scene, options).stats; });
        bareHits = bare.measure([&] { return bareLoop(*scene, all, hitDistance, hitTriangle); });
        sampleCount = sampling.measure([&] { return sampleAll(raster, surface, false); });
        setup.measure([&] { return sampleAll(raster, surface, true); });
    }
    const double n = double(all.size());
    std::printf("%-30s %6s %10s %8s %8s %8s %8s %8s\n", "case (fastest of 3)", "size", "rays",
                "wall s", "Mrays/s", "ratio", "cpu s", "ratio");
    auto line = [&](const std::string& name, double count, const Timing& t) {
        std::printf("%-30s %6d %10.0f %8.3f %8.2f %8.2f %8.3f %8.2f\n", name.c_str(), size, count,
                    t.wall, count / t.wall * 1e-6, t.wall / bare.wall, t.cpu, t.cpu / bare.cpu);
    };
    line("bare embree rtcIntersect16", n, bare);
    line(fmt::format("baker ray stage {} spp", samples), double(stats.rays), bake);
    line("  of it: texel sampling", double(sampleCount), sampling);
    line("  of it: sampling + ray setup", double(sampleCount), setup);
    if (bareHits != stats.hits || sampleCount != all.size())
        std::printf("warning: counts differ (bare hits %llu, baker hits %llu, samples %llu)\n",
                    (unsigned long long)bareHits, (unsigned long long)stats.hits,
                    (unsigned long long)sampleCount);
    return 0;
}

// The bare loop's secondary half: every ray of `all` cast one by one (rtcOccluded1, or
// rtcIntersect1 when `nearest`), results stored into an array touched beforehand.
uint64_t bareSecondary(const RayScene& scene, const std::vector<BakeRay>& all, bool nearest,
                       std::vector<float>& result) {
    RTCScene native = static_cast<RTCScene>(scene.nativeScene());
    std::atomic<uint64_t> blocked{0};
    parallelFor(all.size(), 4096, [&](size_t begin, size_t end) {
        uint64_t local = 0;
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        for (size_t r = begin; r < end; ++r) {
            const BakeRay& ray = all[r];
            RTCRayHit rh;
            rh.ray.org_x = ray.origin.x, rh.ray.org_y = ray.origin.y, rh.ray.org_z = ray.origin.z;
            rh.ray.dir_x = ray.direction.x, rh.ray.dir_y = ray.direction.y;
            rh.ray.dir_z = ray.direction.z;
            rh.ray.tnear = ray.tNear, rh.ray.tfar = ray.tFar, rh.ray.time = 0;
            rh.ray.mask = ~0u, rh.ray.id = 0, rh.ray.flags = 0;
            if (nearest) {
                rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                rtcIntersect1(native, &context, &rh);
                const bool hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
                local += hit;
                result[r] = hit ? rh.ray.tfar : -1.0f;
            } else {
                rtcOccluded1(native, &context, &rh.ray);
                const bool hit = rh.ray.tfar < 0;
                local += hit;
                result[r] = hit ? 1.0f : 0.0f;
            }
        }
        blocked += local;
    });
    return blocked.load();
}

// The ray stage of maps with secondary rays against a bare loop casting the same rays.
int secondary(const std::string& dir, int size, int raysPerHit) {
    std::optional<BenchPair> pair = loadBenchPair(dir);
    if (!pair) return 3;
    const Mesh* low = &pair->low;
    const RayScene* scene = &pair->scene;
    const CageCorners& cage = pair->cage;
    const float diagonal = glm::length(scene->bounds().extent());
    BakeOptions options;
    options.width = options.height = size;
    options.aoRays = raysPerHit;
    options.aoDistanceMeshUnits = options.thicknessDistanceMeshUnits = 0.1f * diagonal;
    const std::vector<BakeRay> primary = bakeRays(*low, cage, options);
    std::vector<float> hitDistance(primary.size(), 0.0f);
    std::vector<uint32_t> hitTriangle(primary.size(), 0);
    // The secondary rays of every primary hit, as the baker makes them (seeded by ray index
    // here, by texel there: the same distribution and count).
    std::vector<BakeHit> hits(primary.size());
    for (size_t i = 0; i < primary.size(); i += 16)
        scene->intersect16(&primary[i], &hits[i], int(std::min<size_t>(16, primary.size() - i)));
    const SecondaryRays rays{raysPerHit, options.aoDistanceMeshUnits,
                             1e-5f * glm::length(scene->bounds().extent())};
    std::vector<BakeRay> occlusion, thickness;
    for (size_t i = 0; i < hits.size(); ++i)
        if (hits[i].hit) {
            occlusionRaysOf(*scene, hits[i], rays, hash32(uint32_t(i)), occlusion);
            thicknessRaysOf(*scene, hits[i], rays, hash32(uint32_t(i)) ^ 0x5bd1e995u, thickness);
        }
    std::vector<float> results(std::max(occlusion.size(), thickness.size()), 0.0f);

    struct Case {
        const char* name;
        std::vector<BakeMap> maps;
        const std::vector<BakeRay>* secondaries;
        bool nearest;
    };
    const Case cases[] = {
        {"ao + bent-normal", {BakeMap::kAmbientOcclusion, BakeMap::kBentNormal}, &occlusion, false},
        {"thickness", {BakeMap::kThickness}, &thickness, true},
    };
    std::printf("%-34s %6s %12s %8s %8s %8s %8s\n", "case (fastest of 3)", "size", "rays", "wall s",
                "ratio", "cpu s", "ratio");
    for (const Case& c : cases) {
        options.maps = c.maps;
        Timing bake, bare;
        BakeStats stats;
        for (int round = 0; round < 3; ++round) {
            stats = bake.measure([&] { return bakeMaps(*low, cage, *scene, options).stats; });
            bare.measure([&] {
                return bareLoop(*scene, primary, hitDistance, hitTriangle) +
                       bareSecondary(*scene, *c.secondaries, c.nearest, results);
            });
        }
        const double count = double(primary.size() + c.secondaries->size());
        std::printf("%-34s %6d %12.0f %8.3f %8s %8.3f %8s\n",
                    fmt::format("bare embree, {} rays/hit", raysPerHit).c_str(), size, count,
                    bare.wall, "1.00", bare.cpu, "1.00");
        std::printf("%-34s %6d %12.0f %8.3f %8.2f %8.3f %8.2f\n",
                    fmt::format("baker {}", c.name).c_str(), size,
                    double(stats.rays + stats.aoRays + stats.thicknessRays), bake.wall,
                    bake.wall / bare.wall, bake.cpu, bake.cpu / bare.cpu);
    }
    return 0;
}

// Names each triangle's part by the octant of its centroid: part<k>_low / part<k>_high.
void cutIntoOctants(Mesh& mesh, const char* suffix) {
    mesh.partNames.clear();
    for (int k = 0; k < 8; ++k) mesh.partNames.push_back(fmt::format("part{}{}", k, suffix));
    mesh.trianglePart.resize(mesh.triangleCount());
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::vec3 c = mesh.cornerPosition(3 * t) + mesh.cornerPosition(3 * t + 1) +
                            mesh.cornerPosition(3 * t + 2);
        mesh.trianglePart[t] = uint32_t((c.x > 0) + 2 * (c.y > 0) + 4 * (c.z > 0));
    }
}

int groups(const std::string& dir, int size) {
    Result<Mesh> lowRead = readMesh(dir + "/low.obj");
    Result<Mesh> high = readMesh(dir + "/high.obj");
    if (!lowRead || !high) {
        std::fprintf(stderr, "error: run `bench_bake make-pair %s` first\n", dir.c_str());
        return 3;
    }
    cutIntoOctants(*lowRead, "_low");
    cutIntoOctants(*high, "_high");
    Result<Mesh> low = withTangents(*lowRead, TangentMethod::kMikkTSpace);
    if (!low) return 3;
    const CageCorners cage = extrudedCage(*lowRead, 0.02f);
    BakeOptions options;
    options.width = options.height = size;
    options.maps = {BakeMap::kNormal};
    Timing none, name;
    uint64_t hitsNone = 0, hitsName = 0;
    for (int round = 0; round < 3; ++round) {
        hitsNone = none.measure([&] {
            Result<RayScene> scene = RayScene::build(*high, "high");
            return bakeMaps(*low, cage, *scene, options).stats.hits;
        });
        hitsName = name.measure([&] {
            Result<std::vector<BakeGroup>> g = matchPartsByName(*low, *high, "low", "high", {});
            Mesh copy;
            copy.positions = high->positions, copy.indices = high->indices;
            Result<std::vector<RayScene>> scenes = buildGroupScenes(std::move(copy), *g, "high");
            return bakeGroupedMaps(*low, cage, *g, *scenes, options).stats.hits;
        });
    }
    std::printf("%-40s %6s %8s %8s %8s %8s\n", "case (fastest of 3, bvh + rays)", "size", "wall s",
                "ratio", "cpu s", "ratio");
    std::printf("%-40s %6d %8.3f %8.2f %8.3f %8.2f\n", "--match none (1 scene)", size, none.wall,
                1.0, none.cpu, 1.0);
    std::printf("%-40s %6d %8.3f %8.2f %8.3f %8.2f\n", "--match name (8 parts, 8 scenes)", size,
                name.wall, name.wall / none.wall, name.cpu, name.cpu / none.cpu);
    std::printf("hits: none %llu, name %llu\n", (unsigned long long)hitsNone,
                (unsigned long long)hitsName);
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
    if (job == "secondary")
        return secondary(dir, argc > 3 ? std::atoi(argv[3]) : 1024,
                         argc > 4 ? std::atoi(argv[4]) : 16);
    if (job == "rays")
        return rays(dir, argc > 3 ? std::atoi(argv[3]) : 2048, argc > 4 ? std::atoi(argv[4]) : 1);
    if (job == "groups") return groups(dir, argc > 3 ? std::atoi(argv[3]) : 2048);
    if (job == "repeat" && argc > 5)
        return rays(dir, std::atoi(argv[3]), std::atoi(argv[4]), std::max(1, std::atoi(argv[5])),
                    argc > 6 && std::string(argv[6]) == "sampling");
    std::fprintf(stderr, "usage: bench_bake make-pair DIR | rays DIR [SIZE] [SAMPLES] | "
                         "repeat DIR SIZE SAMPLES N [bake|sampling] | groups DIR [SIZE] | "
                         "secondary DIR [SIZE] [RAYS] | "
                         "compare-normals A.png B.png\n");
    return 2;
}
