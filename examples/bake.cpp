// Bakes a tangent-space normal map and an ambient-occlusion map of a high mesh into a low mesh's
// UVs through meso's public API: the same files, byte for byte, as
//   meso bake --high HIGH --low LOW -o OUT.png --map normal --map ao --size 512
// Build it against an installed meso (examples/CMakeLists.txt) and run: bake HIGH LOW OUT.png
#include <meso/meso.h>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: %s HIGH LOW OUT.png\n", argv[0]);
        return 2;
    }
    meso::BakeJob job; // every field not set here keeps `meso bake`'s default
    job.high = argv[1];
    job.low = argv[2];
    job.output = argv[3]; // with two maps: OUT_normal.png and OUT_ao.png
    job.maps = {meso::BakeMap::kNormal, meso::BakeMap::kAmbientOcclusion};
    job.size = 512;

    meso::RunBakeOptions options;
    options.warning = [](const std::string& line) {
        std::fprintf(stderr, "warning: %s\n", line.c_str());
    };
    const meso::Result<meso::BakeJobResult> baked = meso::runBakeJob(job, options);
    if (!baked) {
        std::fprintf(stderr, "error: %s\n", baked.error().message().c_str());
        return int(baked.error().kind);
    }
    for (const std::string& path : baked->outputs) std::printf("wrote %s\n", path.c_str());
    std::printf("%llu of %llu rays hit\n", (unsigned long long)baked->stats.hits,
                (unsigned long long)baked->stats.rays);
    return 0;
}
