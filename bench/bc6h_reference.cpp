// BC6H decoding against OpenImageIO's DDS reader, bit for bit: random blocks of every mode
// (1 .. 14, as many of each, random bits after the mode bits: any endpoint, delta, partition and
// index), in both formats (BC6H_UF16 and BC6H_SF16), written as DDS files by meso, decoded by
// `oiiotool FILE -d half -o FILE.exr` and by meso; every texel's three half floats compared.
// Prints the blocks and mismatches per mode and format. --blocks N per format (default 1048576,
// split into files of 65536 blocks), --seed S. --encode instead measures meso's BC6H encoder
// on Blender's light probes (OpenEXR): log2 RMSE (values below 1e-3 as 1e-3), PSNR of
// Reinhard-tone-mapped values (x / (1 + x), gamma 1/2.2), the modes used and Mpix/s.
//
//   build/bin/bench_bc6h_reference [--blocks N] [--seed S]
//   build/bin/bench_bc6h_reference --encode
#include <meso/io/texture/block_texture.h>
#include <meso/io/image/image_io.h>
#include <meso/io/image/oiio_backend.h>
#include <meso/maps/bc6h_layout.h>
#include <meso/maps/block_compression.h>

#include <meso/core/parallel.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <unistd.h>

using namespace meso;
namespace fs = std::filesystem;

namespace {

int encodeReport() {
    const std::string dir = "/usr/share/blender/datafiles/studiolights/world/";
    std::printf("BC6H (UF16) encode, modes 11-14, on Blender's light probes\n\n");
    std::printf("%-12s %10s %10s %8s %8s %8s %8s %14s %14s\n", "probe", "log2_rmse", "tm_psnr",
                "mode11", "mode12", "mode13", "mode14", "Mpix/s 1 thr", "Mpix/s all");
    for (const char* name : {"courtyard", "forest", "night", "city", "sunset"}) {
        const Result<LoadedImage> loaded = readImage(dir + name + ".exr");
        if (!loaded) {
            std::printf("%-12s not found (Debian blender)\n", name);
            continue;
        }
        const Image& source = loaded->image;
        const auto encodeTime = [&](int threads) {
            ThreadLimit limit(threads);
            const auto a = std::chrono::steady_clock::now();
            const BlockImage blocks = encodeBlocks(source, BlockFormat::kBc6h);
            return std::make_pair(
                std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count(),
                blocks);
        };
        const auto [one, blocks] = encodeTime(1);
        const double all = encodeTime(activeThreadCount()).first;
        const Image decoded = *decodeBlocks(blocks);
        double logSum = 0, toneSum = 0;
        const auto tone = [](double v) {
            return std::pow(std::max(v, 0.0) / (1 + std::max(v, 0.0)), 1 / 2.2);
        };
        for (size_t i = 0; i < source.pixelCount(); ++i)
            for (int c = 0; c < 3; ++c) {
                const double a = source.data()[i * size_t(source.channels()) + size_t(c)];
                const double b = decoded.data()[i * 3 + size_t(c)];
                const double l = std::log2(std::max(a, 1e-3)) - std::log2(std::max(b, 1e-3));
                const double t = tone(a) - tone(b);
                logSum += l * l, toneSum += t * t;
            }
        const double n = 3.0 * double(source.pixelCount());
        long modes[15] = {};
        for (size_t b = 0; b < blocks.bytes.size(); b += 16)
            ++modes[bc6hBlockMode(&blocks.bytes[b])];
        const double mpix = double(source.pixelCount()) / 1e6;
        std::printf("%-12s %10.4f %9.2f dB %8ld %8ld %8ld %8ld %14.2f %14.2f\n", name,
                    std::sqrt(logSum / n), 10 * std::log10(n / toneSum), modes[11], modes[12],
                    modes[13], modes[14], mpix / one, mpix / all);
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    if (argc == 2 && std::string(argv[1]) == "--encode") return encodeReport();
    long total = 1 << 20;
    unsigned seed = 1;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--blocks" && i + 1 < argc)
            total = std::atol(argv[++i]);
        else if (a == "--seed" && i + 1 < argc)
            seed = unsigned(std::atol(argv[++i]));
        else {
            std::fprintf(stderr, "usage: bench_bc6h_reference [--blocks N] [--seed S]\n");
            return 2;
        }
    }
    if (std::system("command -v oiiotool >/dev/null 2>&1") != 0) {
        std::fprintf(stderr, "needs oiiotool (Debian openimageio-tools)\n");
        return 1;
    }
    const fs::path dir =
        fs::temp_directory_path() / ("meso-bench-bc6h-" + std::to_string(getpid()));
    fs::create_directories(dir);
    const int side = 1024; // texels: 256 × 256 blocks = 65536 per file
    const long perFile = long(side / 4) * (side / 4);
    std::mt19937_64 random(seed);
    long blocks[2][15] = {}, mismatches[2][15] = {};
    const auto start = std::chrono::steady_clock::now();
    for (int s = 0; s < 2; ++s) {
        const bool isSigned = s == 1;
        for (long done = 0; done < total; done += perFile) {
            BlockImage level;
            level.format = isSigned ? BlockFormat::kBc6hSigned : BlockFormat::kBc6h;
            level.width = level.height = side;
            level.bytes.resize(size_t(perFile) * 16);
            std::vector<int> modes(static_cast<size_t>(perFile));
            for (long b = 0; b < perFile; ++b) {
                uint8_t* block = level.bytes.data() + b * 16;
                for (int i = 0; i < 16; i += 8) {
                    const uint64_t bits = random();
                    std::memcpy(block + i, &bits, 8);
                }
                const int mode = int((done + b) % 14) + 1;
                const Bc6hMode& m = bc6hMode(mode);
                const int mask = (1 << m.modeBitCount) - 1;
                block[0] = uint8_t((block[0] & ~mask) | m.modeBits);
                modes[size_t(b)] = mode;
            }
            BlockTexture texture;
            texture.format = level.format;
            texture.levels.push_back(level);
            const std::string dds = (dir / "random.dds").string(), exr = dds + ".exr";
            if (Status w = writeBlockTexture(dds, dds, texture); !w) {
                std::fprintf(stderr, "error: %s\n", w.error().message().c_str());
                return 1;
            }
            const std::string command = "oiiotool '" + dds + "' -d half -o '" + exr + "'";
            if (std::system((command + " >/dev/null 2>&1").c_str()) != 0) {
                std::fprintf(stderr, "failed: %s\n", command.c_str());
                return 1;
            }
            // Through OpenImageIO as it is: SF16's mode 14 can hold -32768, which finishes to
            // the half -infinity (readImage refuses non-finite values).
            const Result<LoadedImage> reference = readImageThroughOiio(exr);
            const Result<Image> meso = decodeBlocks(level);
            if (!reference || !meso || reference->image.channels() != 3) {
                std::fprintf(stderr, "cannot read the decoded images\n");
                return 1;
            }
            const int wide = side / 4;
            for (long b = 0; b < perFile; ++b) {
                const int bx = int(b % wide), by = int(b / wide);
                bool same = true;
                for (int t = 0; t < 16 && same; ++t) {
                    const float* p = reference->image.pixel(bx * 4 + t % 4, by * 4 + t / 4);
                    const float* q = meso->pixel(bx * 4 + t % 4, by * 4 + t / 4);
                    same = std::memcmp(p, q, 3 * sizeof(float)) == 0;
                }
                ++blocks[s][modes[size_t(b)]];
                mismatches[s][modes[size_t(b)]] += !same;
            }
        }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("BC6H decode against OpenImageIO (oiiotool -d half), random blocks, seed %u\n\n",
                seed);
    std::printf("%-6s %12s %10s %12s %10s\n", "mode", "UF16 blocks", "mismatch", "SF16 blocks",
                "mismatch");
    long all = 0, bad = 0;
    for (int m = 1; m <= 14; ++m) {
        std::printf("%-6d %12ld %10ld %12ld %10ld\n", m, blocks[0][m], mismatches[0][m],
                    blocks[1][m], mismatches[1][m]);
        all += blocks[0][m] + blocks[1][m];
        bad += mismatches[0][m] + mismatches[1][m];
    }
    std::printf("\n%ld blocks (%ld texels), %ld mismatched, %.1f s\n", all, all * 16, bad, seconds);
    fs::remove_all(dir);
    return bad == 0 ? 0 : 1;
}
