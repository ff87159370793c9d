// Block compression against NVIDIA Texture Tools' nvcompress, measured side by side in one run:
// a 2048² tangent-space normal map (the bricks sample tiled 4×4 with fine grain, through
// height2normal) as BC5, and its height map as BC4. For each: the whole command (read PNG,
// encode, write DDS) as wall time, median of --repeats, with its ratio to nvcompress; the error
// of the decoded file against the source (BC5: mean, p99 and max angle of the rebuilt normal;
// BC4: PSNR), both files decoded by meso's DDS reader (nvcompress writes ATI1 / ATI2 FourCCs);
// and bytes per texel of every format. --docs DIR writes the error picture to
// DIR/docs/images/block_compression_bc5_error.png.
//
//   build/bin/bench_block_compression [--size N] [--repeats R] [--docs DIR]
#include <meso/core/parallel.h>
#include <meso/io/texture/block_texture.h>
#include <meso/io/image/image_io.h>
#include <meso/io/image/png_strips.h>
#include <meso/maps/block_compression.h>
#include <meso/maps/encoding.h>
#include <meso/maps/height_to_normal.h>
#include <meso_support/core/command_timing.h>
#include <meso_support/maps/texture_bench.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <unistd.h>
#include <vector>

using namespace meso;
namespace fs = std::filesystem;

namespace {

// Copies a PNG without its "meST" chunk (io/image/png_strips.h).
void writeWithoutStripChunk(const std::string& from, const std::string& to) {
    std::ifstream in(from, std::ios::binary);
    const std::string png{std::istreambuf_iterator<char>(in), {}};
    std::string out = png.substr(0, 8);
    for (size_t at = 8; at + 12 <= png.size();) {
        const uint32_t size = uint32_t(uint8_t(png[at])) << 24 |
                              uint32_t(uint8_t(png[at + 1])) << 16 |
                              uint32_t(uint8_t(png[at + 2])) << 8 | uint32_t(uint8_t(png[at + 3]));
        if (png.compare(at + 4, 4, kPngStripChunk) != 0) out += png.substr(at, 12 + size);
        at += 12 + size;
    }
    std::ofstream(to, std::ios::binary) << out;
}

struct AngleStats {
    double mean = 0, p99 = 0, max = 0;
    std::vector<float> perTexel; // degrees
};

AngleStats angularError(const Image& source, const Image& decodedCodes) {
    AngleStats s;
    s.perTexel.resize(source.pixelCount());
    const Result<Image> a = decodeNormalMap(source, Encoding::kRgb8);
    const Result<Image> b = decodeNormalMap(decodedCodes, Encoding::kRgb16);
    for (size_t i = 0; i < source.pixelCount(); ++i) {
        const float* p = a->data() + 3 * i;
        const float* q = b->data() + 3 * i;
        const double d = double(p[0]) * q[0] + double(p[1]) * q[1] + double(p[2]) * q[2];
        s.perTexel[i] = float(std::acos(std::clamp(d, -1.0, 1.0)) * 180 / std::numbers::pi);
        s.mean += s.perTexel[i];
    }
    s.mean /= double(source.pixelCount());
    std::vector<float> sorted = s.perTexel;
    std::sort(sorted.begin(), sorted.end());
    s.p99 = sorted[size_t(0.99 * double(sorted.size() - 1))];
    s.max = sorted.back();
    return s;
}

std::string fmtRatio(double r) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.2fx", r);
    return text;
}

// Angle in degrees as a colour: black 0°, through red to yellow at `top` and white beyond.
void heat(float degrees, float top, float* rgb) {
    const float t = std::clamp(degrees / top, 0.0f, 1.0f);
    rgb[0] = std::min(1.0f, 2 * t), rgb[1] = std::clamp(2 * t - 1, 0.0f, 1.0f);
    rgb[2] = degrees > top ? 1.0f : 0.0f;
}

// Crop | meso's error | nvcompress's error, each `crop`² texels magnified 2×.
Image errorPicture(const Image& source, const AngleStats& meso, const AngleStats& nv, int crop) {
    const int scale = 2, gap = 4, side = crop * scale;
    Image out(3 * side + 2 * gap, side, 3);
    for (float& v : out.values()) v = 1.0f;
    const int w = source.width();
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
            const size_t i = size_t(y / scale) * size_t(w) + size_t(x / scale);
            std::memcpy(out.pixel(x, y), source.pixel(x / scale, y / scale), 3 * sizeof(float));
            heat(meso.perTexel[i], 4.0f, out.pixel(side + gap + x, y));
            heat(nv.perTexel[i], 4.0f, out.pixel(2 * (side + gap) + x, y));
        }
    return out;
}

} // namespace

int main(int argc, char** argv) {
    int size = 2048, repeats = 3;
    std::string docs;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--size" && i + 1 < argc)
            size = std::atoi(argv[++i]);
        else if (a == "--repeats" && i + 1 < argc)
            repeats = std::atoi(argv[++i]);
        else if (a == "--docs" && i + 1 < argc)
            docs = argv[++i];
        else {
            std::fprintf(stderr,
                         "usage: bench_block_compression [--size N] [--repeats R] [--docs DIR]\n");
            return 2;
        }
    }
    const std::string meso = programBesideThisOne("meso");
    const fs::path dir = fs::temp_directory_path() / ("meso-bench-bc-" + std::to_string(getpid()));
    fs::create_directories(dir);
    const auto at = [&](const char* name) { return (dir / name).string(); };

    const Image height = bricksWithGrain(MESO_SOURCE_DIR, size);
    HeightToNormalSettings settings;
    settings.heightScaleTexels = 4;
    const Image normalCodes =
        heightToEncodedNormals(height, settings, Encoding::kRgb8, Dither::kNone);
    ImageWriteOptions png;
    (void)writeImage(at("normal.png"), normalCodes, png);
    (void)writeImage(at("height.png"), height, png);
    // nvcompress 2.0.8 misreads PNG files (12.7 dB against the source): it reads the same
    // pixels from TGA, and meso is timed on both files.
    (void)writeImage(at("normal.tga"), normalCodes, png);
    (void)writeImage(at("height.tga"), height, png);
    const Image normalSource = readImage(at("normal.png"))->image; // the 8-bit codes as stored
    const Image heightSource = readImage(at("height.png"))->image;
    const bool haveNvtt = haveCommand("nvcompress");

    std::printf("Block compression, %d² maps, whole runs median of %d, %d threads\n\n", size,
                repeats, activeThreadCount());
    std::printf("%-43s %7s %7s %8s %9s %8s %8s %8s\n", "case", "wall_s", "cpu_s", "speedup",
                "mean_deg", "p99_deg", "max_deg", "psnr_db");
    const auto row = [](const char* name, const RunTime& t, double speedup, const char* rest) {
        std::printf("%-43s %7.3f %7.3f %8s %s\n", name, t.wall, t.cpu,
                    speedup > 0 ? fmtRatio(speedup).c_str() : "-", rest);
    };
    const std::string nvBc5 =
        "nvcompress -bc5 -normal -nomips '" + at("normal.tga") + "' '" + at("nv_bc5.dds") + "'";
    const std::string mesoBc5 = "'" + meso + "' convert '" + at("normal.png") + "' -o '" +
                                at("meso_bc5.dds") + "' --format bc5 --quiet";
    const std::string mesoBc5Tga = "'" + meso + "' convert '" + at("normal.tga") + "' -o '" +
                                   at("meso_bc5_tga.dds") + "' --format bc5 --quiet";
    // The same file without meso's strip chunk: read as a PNG from another tool is (one zlib
    // stream, inflated whole); and the file as OpenImageIO's oiiotool writes it (libpng's own
    // filter choices and deflate), where oiiotool is installed.
    writeWithoutStripChunk(at("normal.png"), at("normal_plain.png"));
    const std::string mesoBc5Plain = "'" + meso + "' convert '" + at("normal_plain.png") +
                                     "' -o '" + at("meso_bc5_plain.dds") + "' --format bc5 --quiet";
    const bool haveOiiotool =
        haveCommand("oiiotool") &&
        std::system(
            ("oiiotool '" + at("normal.png") + "' -o '" + at("normal_oiio.png") + "'").c_str()) ==
            0;
    const std::string mesoBc5Oiio = "'" + meso + "' convert '" + at("normal_oiio.png") + "' -o '" +
                                    at("meso_bc5_oiio.dds") + "' --format bc5 --quiet";
    const std::string nvBc4 =
        "nvcompress -bc4 -nomips '" + at("height.tga") + "' '" + at("nv_bc4.dds") + "'";
    const RunTime tNvBc5 = haveNvtt ? medianRun(nvBc5, repeats) : RunTime{};
    const RunTime tMesoBc5 = medianRun(mesoBc5, repeats);
    const RunTime tMesoBc5Tga = medianRun(mesoBc5Tga, repeats);
    const RunTime tMesoBc5Plain = medianRun(mesoBc5Plain, repeats);
    const RunTime tMesoBc5Oiio = haveOiiotool ? medianRun(mesoBc5Oiio, repeats) : RunTime{};
    const RunTime tNvBc4 = haveNvtt ? medianRun(nvBc4, repeats) : RunTime{};
    const auto t0 = std::chrono::steady_clock::now();
    const BlockImage bc4 = encodeBlocks(heightSource, BlockFormat::kBc4);
    const auto t1 = std::chrono::steady_clock::now();
    (void)encodeBlocks(normalSource, BlockFormat::kBc5, BlockContent::kTangentNormal);
    const auto t2 = std::chrono::steady_clock::now();
    const double tMesoBc4 = std::chrono::duration<double>(t1 - t0).count();
    const double tMesoBc5Encode = std::chrono::duration<double>(t2 - t1).count();

    const AngleStats mesoError = angularError(normalSource, readImageOrExit(at("meso_bc5.dds")));
    const AngleStats mesoTgaError =
        angularError(normalSource, readImageOrExit(at("meso_bc5_tga.dds")));
    const auto angles = [](const AngleStats& e) {
        char text[96];
        std::snprintf(text, sizeof(text), "%9.3f %8.3f %8.3f %8s", e.mean, e.p99, e.max, "-");
        return std::string(text);
    };
    const auto decibels = [](double db) {
        char text[96];
        std::snprintf(text, sizeof(text), "%9s %8s %8s %8.2f", "-", "-", "-", db);
        return std::string(text);
    };
    AngleStats nvError;
    if (haveNvtt) {
        nvError = angularError(normalSource, readImageOrExit(at("nv_bc5.dds")));
        row("nvcompress -bc5 -normal -nomips (.tga)", tNvBc5, 1.0, angles(nvError).c_str());
    }
    row("meso convert --format bc5 (.png)", tMesoBc5, haveNvtt ? tNvBc5.wall / tMesoBc5.wall : 0,
        angles(mesoError).c_str());
    row("meso convert --format bc5 (.png, 1 stream)", tMesoBc5Plain,
        haveNvtt ? tNvBc5.wall / tMesoBc5Plain.wall : 0,
        angles(angularError(normalSource, readImageOrExit(at("meso_bc5_plain.dds")))).c_str());
    if (haveOiiotool)
        row("meso convert --format bc5 (oiiotool .png)", tMesoBc5Oiio,
            haveNvtt ? tNvBc5.wall / tMesoBc5Oiio.wall : 0,
            angles(angularError(normalSource, readImageOrExit(at("meso_bc5_oiio.dds")))).c_str());
    row("meso convert --format bc5 (.tga)", tMesoBc5Tga,
        haveNvtt ? tNvBc5.wall / tMesoBc5Tga.wall : 0, angles(mesoTgaError).c_str());
    row("meso encodeBlocks bc5 (in memory, wall)", {tMesoBc5Encode, 0}, 0,
        angles(mesoError).c_str());
    if (haveNvtt)
        row("nvcompress -bc4 -nomips (.tga)", tNvBc4, 1.0,
            decibels(psnr(heightSource, readImageOrExit(at("nv_bc4.dds")), 0, 1)).c_str());
    row("meso encodeBlocks bc4 (in memory, wall)", {tMesoBc4, 0}, 0,
        decibels(psnr(heightSource, *decodeBlocks(bc4), 0, 1)).c_str());

    std::printf("\n%-44s %10s %14s\n", "format", "bits/texel", "file bytes/tx");
    const double texels = double(size) * size;
    std::printf("%-44s %10s %14.3f\n", "PNG rgb8 (source, deflated)", "24",
                double(fs::file_size(at("normal.png"))) / texels);
    const Image colour = normalSource; // any RGB content sizes a bc7 file the same
    for (BlockFormat f : {BlockFormat::kBc4, BlockFormat::kBc5, BlockFormat::kBc7}) {
        const std::string path =
            at((std::string("size_") + blockFormatInfo(f).name + ".ktx2").c_str());
        ImageWriteOptions o;
        o.blockFormat = f;
        o.metadata = {{"map", f == BlockFormat::kBc5 ? "normal" : "data"}};
        (void)writeImage(path, f == BlockFormat::kBc4 ? heightSource : colour, o);
        std::printf("%-44s %10.0f %14.3f\n",
                    (std::string(blockFormatInfo(f).name) + " (.ktx2)").c_str(), bitsPerTexel(f),
                    double(fs::file_size(path)) / texels);
    }
    if (!docs.empty() && haveNvtt) {
        const fs::path images = fs::path(docs) / "docs" / "images";
        fs::create_directories(images);
        const int crop = std::min(256, size);
        // A mortar corner: where the map's slopes change fastest.
        Image window(crop, crop, 3);
        AngleStats mesoCrop, nvCrop;
        mesoCrop.perTexel.resize(size_t(crop) * size_t(crop));
        nvCrop.perTexel.resize(mesoCrop.perTexel.size());
        for (int y = 0; y < crop; ++y)
            for (int x = 0; x < crop; ++x) {
                const size_t i = size_t(y) * size_t(size) + size_t(x);
                std::memcpy(window.pixel(x, y), normalSource.pixel(x, y), 3 * sizeof(float));
                mesoCrop.perTexel[size_t(y * crop + x)] = mesoError.perTexel[i];
                nvCrop.perTexel[size_t(y * crop + x)] = nvError.perTexel[i];
            }
        const std::string path = (images / "block_compression_bc5_error.png").string();
        (void)writeImage(path, errorPicture(window, mesoCrop, nvCrop, crop), png);
        std::printf("\nwrote %s\n", path.c_str());
    }
    fs::remove_all(dir);
    return 0;
}
