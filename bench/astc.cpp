// ASTC beside BC5 on a tangent-space normal map, and KTX2 sizes with and without zstd.
//
// The map: the bricks sample tiled 4×4 with a fine sin·sin grain, through height2normal (the
// same map bench_block_compression times against nvcompress). Each case encodes it in memory on
// all threads (median of --repeats) and decodes it with meso's reader; the table gives wall and
// CPU seconds, Mpix/s (wall, and per core: by CPU time), the ratio of BC5's CPU time to the
// case's, bits a texel and the angle between the source normal and the one rebuilt from the
// decoded x, y (mean, p99, max). ASTC runs astcenc's
// "medium" search in the two normal layouts (xxxy: x in RGB, y in A; rg). Every case is also
// encoded on one thread and the bytes compared (same: the same bytes at 1 and N threads).
//
// The second table: .ktx2 bytes of the height (bc4), the normal map (bc5, astc 6x6 and 8x8) and
// a brick base colour (bc7, astc 4x4 and 6x6, sRGB) without supercompression and with zstd
// levels 3 and 19, and the share zstd saves.
//
//   build/bin/bench_astc [--size N] [--repeats R]
#include <meso/core/parallel.h>
#include <meso/io/texture/block_texture.h>
#include <meso/io/texture/ktx2_file.h>
#include <meso/io/image/image_io.h>
#include <meso/maps/astc.h>
#include <meso/maps/block_compression.h>
#include <meso/maps/height_to_normal.h>
#include <meso_support/core/command_timing.h>
#include <meso_support/maps/texture_bench.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

using namespace meso;

namespace {

// A base colour of the same bricks: red-brown bricks and grey mortar by height, with a
// per-texel grain, as 8-bit sRGB codes.
Image brickColour(const Image& height) {
    Image c(height.width(), height.height(), 3);
    for (int y = 0; y < height.height(); ++y)
        for (int x = 0; x < height.width(); ++x) {
            const float h = std::clamp(height.at(x, y, 0), 0.0f, 1.0f);
            const float grain = 0.06f * float(std::sin(x * 2.1) * std::cos(y * 1.7));
            const float brick = std::clamp((h - 0.3f) * 4.0f, 0.0f, 1.0f);
            float* p = c.pixel(x, y);
            p[0] = std::round(std::clamp(0.55f + 0.2f * brick + grain, 0.0f, 1.0f) * 255) / 255;
            p[1] = std::round(std::clamp(0.5f - 0.2f * brick + grain, 0.0f, 1.0f) * 255) / 255;
            p[2] = std::round(std::clamp(0.48f - 0.25f * brick + grain, 0.0f, 1.0f) * 255) / 255;
        }
    return c;
}

struct AngleStats {
    double mean = 0, p99 = 0, max = 0;
};

// Angles between the normals of `codes` (c = n/2 + 1/2) and the unit normals `rebuilt`.
AngleStats angles(const Image& codes, const Image& rebuilt) {
    std::vector<double> a(codes.pixelCount());
    for (size_t i = 0; i < a.size(); ++i) {
        double n[3], length = 0, dot = 0;
        for (int c = 0; c < 3; ++c)
            n[c] = codes.data()[3 * i + size_t(c)] * 2.0 - 1.0, length += n[c] * n[c];
        for (int c = 0; c < 3; ++c) dot += n[c] * rebuilt.data()[3 * i + size_t(c)];
        a[i] = std::acos(std::clamp(dot / std::sqrt(length), -1.0, 1.0)) * 180 / std::numbers::pi;
    }
    AngleStats s;
    for (double v : a) s.mean += v;
    s.mean /= double(a.size());
    std::sort(a.begin(), a.end());
    s.p99 = a[size_t(double(a.size() - 1) * 0.99)];
    s.max = a.back();
    return s;
}

double seconds(const std::chrono::steady_clock::time_point& a,
               const std::chrono::steady_clock::time_point& b) {
    return std::chrono::duration<double>(b - a).count();
}

} // namespace

int main(int argc, char** argv) {
    int size = 1024, repeats = 3;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--size")) size = std::atoi(argv[i + 1]);
        if (!std::strcmp(argv[i], "--repeats")) repeats = std::max(1, std::atoi(argv[i + 1]));
    }
    const Image height = bricksWithGrain(MESO_SOURCE_DIR, size);
    HeightToNormalSettings settings;
    settings.heightScaleTexels = 4;
    const Image normals = heightToNormals(height, settings);
    Image codes(size, size, 3);
    for (size_t i = 0; i < codes.values().size(); ++i) // 8-bit codes, as a PNG holds them
        codes.values()[i] = std::round((normals.values()[i] * 0.5f + 0.5f) * 255) / 255;
    const double pixels = double(size) * size;

    struct Case {
        const char* name;
        BlockFormat format;
        BlockContent content;
    };
    const Case cases[] = {
        {"bc5", BlockFormat::kBc5, BlockContent::kTangentNormal},
        {"astc 4x4 xxxy", BlockFormat::kAstc4x4, BlockContent::kTangentNormal},
        {"astc 5x5 xxxy", BlockFormat::kAstc5x5, BlockContent::kTangentNormal},
        {"astc 6x6 xxxy", BlockFormat::kAstc6x6, BlockContent::kTangentNormal},
        {"astc 6x6 rg", BlockFormat::kAstc6x6, BlockContent::kTangentNormalRg},
        {"astc 8x8 xxxy", BlockFormat::kAstc8x8, BlockContent::kTangentNormal},
        {"astc 8x8 rg", BlockFormat::kAstc8x8, BlockContent::kTangentNormalRg},
    };
    std::printf("ASTC and BC5 on a %d² tangent-space normal map, in memory, median of %d, %d "
                "threads\n\n",
                size, repeats, activeThreadCount());
    std::printf("%-16s %8s %8s %8s %9s %8s %6s %9s %8s %8s %6s\n", "case", "wall_s", "cpu_s",
                "Mpix/s", "Mpix/s/c", "vs_bc5", "bpt", "mean_deg", "p99_deg", "max_deg", "same");
    double bc5Time = 0;
    for (const Case& c : cases) {
        std::vector<double> times, cpus;
        BlockImage blocks;
        for (int r = 0; r < repeats; ++r) {
            const auto a = std::chrono::steady_clock::now();
            const double cpu = processCpuSeconds();
            blocks = isAstc(c.format) ? encodeAstcBlocks(codes, c.format, c.content, false)
                                      : encodeBlocks(codes, c.format, c.content);
            times.push_back(seconds(a, std::chrono::steady_clock::now()));
            cpus.push_back(processCpuSeconds() - cpu);
        }
        std::sort(times.begin(), times.end());
        std::sort(cpus.begin(), cpus.end());
        const double t = times[times.size() / 2], cpu = cpus[cpus.size() / 2];
        if (c.format == BlockFormat::kBc5) bc5Time = cpu;
        BlockImage single;
        {
            ThreadLimit one(1);
            single = isAstc(c.format) ? encodeAstcBlocks(codes, c.format, c.content, false)
                                      : encodeBlocks(codes, c.format, c.content);
        }
        const Image decoded = isAstc(c.format)
                                  ? astcNormalXy(*decodeAstcBlocks(blocks, false), c.content)
                                  : *decodeBlocks(blocks);
        const AngleStats e = angles(codes, normalsFromBc5(decoded));
        std::printf("%-16s %8.3f %8.3f %8.2f %9.2f %8.4fx %6.2f %9.3f %8.3f %8.3f %6s\n", c.name, t,
                    cpu, pixels / t / 1e6, pixels / cpu / 1e6, bc5Time / cpu,
                    bitsPerTexel(c.format), e.mean, e.p99, e.max, single == blocks ? "yes" : "NO");
    }

    // KTX2 sizes without and with zstd.
    const Image colour = brickColour(height);
    struct SizeCase {
        const char* name;
        const Image* image;
        BlockFormat format;
        bool srgb;
        const char* map;
    };
    const SizeCase sizeCases[] = {
        {"height bc4", &height, BlockFormat::kBc4, false, "height"},
        {"normal bc5", &codes, BlockFormat::kBc5, false, "normal"},
        {"normal astc 6x6", &codes, BlockFormat::kAstc6x6, false, "normal"},
        {"normal astc 8x8", &codes, BlockFormat::kAstc8x8, false, "normal"},
        {"colour bc7", &colour, BlockFormat::kBc7, true, "base_color"},
        {"colour astc 4x4", &colour, BlockFormat::kAstc4x4, true, "base_color"},
        {"colour astc 6x6", &colour, BlockFormat::kAstc6x6, true, "base_color"},
    };
    std::printf("\nKTX2 bytes of one %d² level, without and with zstd\n\n", size);
    std::printf("%-18s %10s %10s %10s %8s %8s %9s\n", "texture", "none", "zstd 3", "zstd 19",
                "saved 3", "saved 19", "zstd3_s");
    for (const SizeCase& s : sizeCases) {
        Result<BlockTexture> texture = encodeBlockTexture(
            std::span<const Image>(s.image, 1), s.format, s.srgb, {{"map", s.map}}, "size.ktx2");
        if (!texture) {
            std::printf("%-18s %s\n", s.name, texture.error().message().c_str());
            continue;
        }
        const size_t none = ktx2FileBytes(*texture).size();
        texture->zstdLevel = 3;
        const auto a = std::chrono::steady_clock::now();
        const size_t z3 = ktx2FileBytes(*texture).size();
        const double t3 = seconds(a, std::chrono::steady_clock::now());
        texture->zstdLevel = 19;
        const size_t z19 = ktx2FileBytes(*texture).size();
        std::printf("%-18s %10zu %10zu %10zu %7.1f%% %7.1f%% %9.3f\n", s.name, none, z3, z19,
                    100.0 * (1 - double(z3) / double(none)),
                    100.0 * (1 - double(z19) / double(none)), t3);
    }
    return 0;
}
