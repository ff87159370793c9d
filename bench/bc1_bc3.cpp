// BC1 and BC3 against NVIDIA Texture Tools' nvcompress (-bc1, -bc3), side by side in one run on
// colour textures: a photograph (Blender's courtyard light probe, tone-mapped to sRGB codes and
// tiled to 2048 × 1024), a base-colour bake (`meso bake --map base-color` of that photograph
// mapped on data/sample/sphere.obj, 2048²) and meso's texture in data/ (the 256² bricks height
// map as grey colour, tiled 4 × 4 to 1024²). BC3 cases add an alpha channel (soft vignette with
// hard-edged holes). For each image and format: the whole command (read the image, encode, write
// DDS) as wall and CPU time, median of --repeats, with nvcompress's wall and CPU time over meso's;
// PSNR of RGB (and alpha for BC3, to 3 decimals: the grey bricks' figures differ in the third) of
// each file decoded by meso's DDS reader against the 8-bit source; and meso's in-memory encode in
// Mpix/s on one thread and on all. nvcompress reads TGA (it misreads PNG, see
// bench_block_compression); meso reads the same pixels from PNG.
//
//   build/bin/bench_bc1_bc3 [--repeats R]
#include <meso/core/parallel.h>
#include <meso/io/image/image_io.h>
#include <meso/maps/block_compression.h>
#include <meso_support/core/command_timing.h>
#include <meso_support/maps/texture_bench.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

using namespace meso;
namespace fs = std::filesystem;

namespace {

// Light-probe radiance to sRGB codes: exposure, Reinhard's x / (1 + x), the sRGB curve.
Image toneMapped(const Image& hdr, int tilesX, int tilesY) {
    Image out(hdr.width() * tilesX, hdr.height() * tilesY, 3);
    for (int y = 0; y < out.height(); ++y)
        for (int x = 0; x < out.width(); ++x)
            for (int c = 0; c < 3; ++c) {
                const float v = 1.5f * hdr.at(x % hdr.width(), y % hdr.height(), c);
                out.at(x, y, c) = linearToSrgb(std::max(v, 0.0f) / (1.0f + std::max(v, 0.0f)));
            }
    return out;
}

// RGB (grey fills it) plus alpha: a soft vignette with hard-edged round holes.
Image withAlpha(const Image& image) {
    Image out(image.width(), image.height(), 4);
    const int c = image.channels();
    for (int y = 0; y < out.height(); ++y)
        for (int x = 0; x < out.width(); ++x) {
            for (int k = 0; k < 3; ++k) out.at(x, y, k) = image.at(x, y, c < 3 ? 0 : k);
            const float u = float(x) / float(out.width()) - 0.5f,
                        v = float(y) / float(out.height()) - 0.5f;
            const float hx = float(x % 96) - 48.0f, hy = float(y % 96) - 48.0f;
            const bool hole = hx * hx + hy * hy < 20.0f * 20.0f;
            out.at(x, y, 3) = hole ? 0.0f : std::clamp(1.2f - 2.0f * (u * u + v * v), 0.0f, 1.0f);
        }
    return out;
}

// 8-bit codes as stored (what both tools read).
Image quantized(Image image) {
    for (float& v : image.values()) v = std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f;
    return image;
}

double encodeMpixPerSecond(const Image& image, BlockFormat format, int threads) {
    ThreadLimit limit(threads);
    double best = 1e30;
    for (int i = 0; i < 3; ++i) {
        const auto a = std::chrono::steady_clock::now();
        (void)encodeBlocks(image, format);
        best = std::min(
            best, std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
    }
    return double(image.pixelCount()) / best / 1e6;
}

} // namespace

int main(int argc, char** argv) {
    int repeats = 3;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--repeats" && i + 1 < argc) {
            repeats = std::atoi(argv[++i]);
        } else {
            std::fprintf(stderr, "usage: bench_bc1_bc3 [--repeats R]\n");
            return 2;
        }
    }
    const std::string meso = programBesideThisOne("meso");
    const fs::path dir =
        fs::temp_directory_path() / ("meso-bench-bc13-" + std::to_string(getpid()));
    fs::create_directories(dir);
    const auto at = [&](const std::string& name) { return (dir / name).string(); };
    const bool haveNvtt = haveCommand("nvcompress");

    // The images, as 8-bit codes.
    std::vector<std::pair<std::string, Image>> images;
    const std::string probe = "/usr/share/blender/datafiles/studiolights/world/courtyard.exr";
    if (fs::exists(probe)) {
        const Image photo = quantized(toneMapped(readImageOrExit(probe), 2, 2));
        images.emplace_back("photo 2048x1024", photo);
        // A base-colour bake of the photograph on the sample sphere.
        ImageWriteOptions png;
        (void)writeImage(at("photo.png"), toneMapped(readImageOrExit(probe), 1, 1), png);
        std::ifstream sphere(std::string(MESO_SOURCE_DIR) + "/data/sample/sphere.obj");
        std::ofstream high(at("high.obj"));
        high << "mtllib high.mtl\nusemtl photo\n" << sphere.rdbuf();
        high.close();
        std::ofstream(at("high.mtl")) << "newmtl photo\nKd 1 1 1\nmap_Kd photo.png\n";
        const std::string bake = "'" + meso + "' bake --high '" + at("high.obj") + "' --low '" +
                                 std::string(MESO_SOURCE_DIR) +
                                 "/data/sample/sphere.obj' --extrude 0.05 --size 2048 --map "
                                 "base-color -q -o '" +
                                 at("base.png") + "'";
        if (std::system((bake + " >/dev/null 2>&1").c_str()) == 0) {
            for (const auto& entry : fs::directory_iterator(dir))
                if (entry.path().filename().string().rfind("base", 0) == 0 &&
                    entry.path().extension() == ".png") {
                    images.emplace_back("base-colour bake 2048x2048",
                                        quantized(readImageOrExit(entry.path().string())));
                    break;
                }
        } else {
            std::fprintf(stderr, "base-colour bake failed: %s\n", bake.c_str());
        }
    }
    {
        // meso's texture in data/, grey as colour, tiled 4 × 4 (1024² from the 256² sample).
        const Image bricks =
            readImageOrExit(std::string(MESO_SOURCE_DIR) + "/data/sample/bricks_height.png");
        Image tiled(bricks.width() * 4, bricks.height() * 4, 3);
        for (int y = 0; y < tiled.height(); ++y)
            for (int x = 0; x < tiled.width(); ++x)
                for (int c = 0; c < 3; ++c)
                    tiled.at(x, y, c) = bricks.at(x % bricks.width(), y % bricks.height(), 0);
        images.emplace_back("bricks (data/) tiled " + std::to_string(tiled.width()) + "x" +
                                std::to_string(tiled.height()),
                            quantized(tiled));
    }

    std::printf("BC1 / BC3 against nvcompress, whole runs median of %d, %d threads\n\n", repeats,
                activeThreadCount());
    std::printf("%-31s %-4s %-16s %7s %7s %8s %8s %8s %8s\n", "image", "fmt", "tool", "wall_s",
                "cpu_s", "speedup", "cpu_x", "rgb_db", "alpha_db");
    for (const auto& [name, rgb] : images) {
        for (const BlockFormat format : {BlockFormat::kBc1, BlockFormat::kBc3}) {
            const bool bc3 = format == BlockFormat::kBc3;
            const Image source = bc3 ? withAlpha(rgb) : rgb;
            ImageWriteOptions options;
            (void)writeImage(at("in.tga"), source, options);
            (void)writeImage(at("in.png"), source, options);
            const char* flag = bc3 ? "-bc3" : "-bc1";
            const std::string nv = "nvcompress " + std::string(flag) + " -nomips '" + at("in.tga") +
                                   "' '" + at("nv.dds") + "'";
            const std::string ours = "'" + meso + "' convert '" + at("in.png") + "' -o '" +
                                     at("meso.dds") + "' --format " + blockFormatInfo(format).name +
                                     " --quiet";
            const RunTime tNv = haveNvtt ? medianRun(nv, repeats) : RunTime{};
            const RunTime tMeso = medianRun(ours, repeats);
            const auto row = [&](const char* tool, const RunTime& t, double speedup,
                                 double cpuRatio, const std::string& file) {
                const Image decoded = readImageOrExit(file);
                char alpha[16] = "-";
                if (bc3) std::snprintf(alpha, sizeof(alpha), "%.3f", psnr(source, decoded, 3, 1));
                std::printf("%-31s %-4s %-16s %7.3f %7.3f %7.2fx %7.2fx %8.3f %8s\n", name.c_str(),
                            blockFormatInfo(format).name, tool, t.wall, t.cpu, speedup, cpuRatio,
                            psnr(source, decoded, 0, 3), alpha);
            };
            if (haveNvtt)
                row(("nvcompress " + std::string(flag)).c_str(), tNv, 1.0, 1.0, at("nv.dds"));
            row("meso convert", tMeso, haveNvtt ? tNv.wall / tMeso.wall : 0,
                haveNvtt ? tNv.cpu / tMeso.cpu : 0, at("meso.dds"));
            std::printf("%-31s %-4s %-16s encode only: %.1f Mpix/s on 1 thread, %.1f on %d\n",
                        name.c_str(), blockFormatInfo(format).name, "meso encodeBlocks",
                        encodeMpixPerSecond(source, format, 1),
                        encodeMpixPerSecond(source, format, activeThreadCount()),
                        activeThreadCount());
        }
    }
    if (!haveNvtt) std::printf("\nnvcompress: not installed (Debian libnvtt-bin)\n");
    fs::remove_all(dir);
    return 0;
}
