// Height and normal maps: encoding error tables, height2normal+encode and normal2height speed
// against single-threaded baselines measured in the same run, and the whole `meso
// height2normal` run against NVIDIA Texture Tools' nvcompress on the same 2048² height map.
// Prints markdown tables (docs/PERFORMANCE.md, "Height and normal maps").
//
//   build/bin/bench_maps [--quick]     --quick: smaller sizes, for a smoke run
#include <meso/core/parallel.h>
#include <meso/io/image/image_io.h>
#include <meso/maps/encoding.h>
#include <meso/maps/height_to_normal.h>
#include <meso/maps/normal_to_height.h>
#include <meso_support/core/command_timing.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

using namespace meso;

namespace {

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

template <class F>
double medianSeconds(int repeats, F f) {
    std::vector<double> t;
    for (int i = 0; i < repeats; ++i) {
        const auto a = std::chrono::steady_clock::now();
        f();
        t.push_back(seconds(a, std::chrono::steady_clock::now()));
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

// --- encoding error table -------------------------------------------------------------------

double angleDegrees(const float* a, const float* b) {
    const double cx = double(a[1]) * b[2] - double(a[2]) * b[1];
    const double cy = double(a[2]) * b[0] - double(a[0]) * b[2];
    const double cz = double(a[0]) * b[1] - double(a[1]) * b[0];
    const double d = double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2];
    return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), d) * 180 / std::numbers::pi;
}

struct ErrorStats {
    double mean = 0, max = 0;
};

ErrorStats encodingError(const Image& normals, Encoding e) {
    const Image decoded = *decodeNormalMap(encodeNormalMap(normals, e), decodingEncoding(e));
    ErrorStats s;
    for (size_t i = 0; i < normals.pixelCount(); ++i) {
        const double a = angleDegrees(normals.data() + 3 * i, decoded.data() + 3 * i);
        s.mean += a, s.max = std::max(s.max, a);
    }
    s.mean /= double(normals.pixelCount());
    return s;
}

Image randomUnitVectors(size_t count, bool upperHemisphere, uint32_t seed) {
    const int width = 1000;
    Image v(width, int((count + width - 1) / width), 3);
    std::mt19937 rng(seed);
    std::normal_distribution<float> gauss;
    for (size_t i = 0; i < v.pixelCount(); ++i) {
        glm::vec3 n;
        do n = glm::vec3(gauss(rng), gauss(rng), gauss(rng));
        while (glm::length(n) < 1e-3f);
        n = glm::normalize(n);
        if (upperHemisphere) n.z = std::abs(n.z);
        float* p = v.data() + 3 * i;
        p[0] = n.x, p[1] = n.y, p[2] = n.z;
    }
    return v;
}

// A real-looking tangent-space map: the bricks sample tiled 4×4 plus fine sin·sin grain.
Image realisticHeight(int size) {
    const Image bricks =
        readImage(std::string(MESO_SOURCE_DIR) + "/data/sample/bricks_height.png")->image;
    Image h(size, size, 1);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const int bx = (x * 4 * bricks.width() / size) % bricks.width();
            const int by = (y * 4 * bricks.height() / size) % bricks.height();
            const double grain = 0.02 * std::sin(x * 0.9) * std::sin(y * 1.3);
            h.at(x, y, 0) = float(bricks.at(bx, by, 0) + grain);
        }
    return h;
}

void encodingTable(bool quick) {
    const size_t count = quick ? 100000 : 1000000;
    const Image sphere = randomUnitVectors(count, false, 1);
    const Image hemisphere = randomUnitVectors(count, true, 2);
    HeightToNormalSettings s;
    s.heightScaleTexels = 8;
    const Image realistic = heightToNormals(realisticHeight(quick ? 512 : 1024), s);
    std::printf("\n### Encoding error (degrees)\n\n");
    std::printf("%zu uniform random unit vectors (rg: the upper hemisphere, as rg holds z ≥ 0), "
                "and a %d² bricks+grain tangent-space map.\n\n",
                count, realistic.width());
    std::printf("| encoding | bits/texel | random mean | random max | map mean | map max |\n");
    std::printf("|---|---:|---:|---:|---:|---:|\n");
    for (Encoding e : allEncodings()) {
        const EncodingInfo& info = encodingInfo(e);
        const ErrorStats r =
            encodingError(info.twoComponent && !info.octahedral ? hemisphere : sphere, e);
        const ErrorStats m = encodingError(realistic, e);
        const int bits = e == Encoding::kFloat32 ? 96
                                                 : (info.twoComponent ? 2 : 3) * info.codeBits +
                                                       (e == Encoding::kRgb10a2 ? 2 : 0);
        std::printf("| %-13s | %3d | %.5f | %.5f | %.5f | %.5f |\n", info.name, bits, r.mean, r.max,
                    m.mean, m.max);
    }
}

// --- height2normal + encode -----------------------------------------------------------------

// The plain version: one thread, one texel at a time, modulo wrap, scalar rgb8 quantization.
Image scalarHeightToRgb8(const Image& height, float scale) {
    const int w = height.width(), h = height.height();
    Image out(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float dx =
                0.5f * scale * (height.at((x + 1) % w, y, 0) - height.at((x + w - 1) % w, y, 0));
            const float dy =
                0.5f * scale * (height.at(x, (y + 1) % h, 0) - height.at(x, (y + h - 1) % h, 0));
            const glm::vec3 n = glm::normalize(glm::vec3(-dx, dy, 1.0f));
            for (int c = 0; c < 3; ++c)
                out.at(x, y, c) = float(quantizeUnorm8(n[c] * 0.5f + 0.5f)) / 255.0f;
        }
    return out;
}

void heightToNormalSpeed(bool quick) {
    const int size = quick ? 1024 : 4096;
    const Image height = realisticHeight(size);
    HeightToNormalSettings s;
    s.heightScaleTexels = 8;
    const int repeats = quick ? 3 : 5;
    const double scalar =
        medianSeconds(quick ? 1 : 3, [&] { (void)scalarHeightToRgb8(height, 8); });
    std::printf("\n### height2normal + encode, %d², excluding file I/O (median of %d)\n\n", size,
                repeats);
    std::printf("\"reused\": output image reused between runs (steady state); \"fresh\": a new "
                "output image each run (its first-touch page faults included).\n\n");
    std::printf("| case | threads | time (s) | speed-up vs scalar |\n|---|---:|---:|---:|\n");
    std::printf("| plain scalar loop, rgb8, fresh (baseline) | 1 | %.4f | 1.00 |\n", scalar);
    for (int threads : {1, 2}) {
        ThreadLimit limit(threads);
        for (auto [e, d] : {std::pair{Encoding::kRgb8, Dither::kNone},
                            std::pair{Encoding::kRgb8, Dither::kBlueNoise},
                            std::pair{Encoding::kOct16, Dither::kNone}}) {
            Image codes;
            const double t =
                medianSeconds(repeats, [&] { heightToEncodedNormals(height, s, e, d, codes); });
            std::printf("| meso central, %s%s, reused | %d | %.4f | %.2f |\n", encodingInfo(e).name,
                        d == Dither::kBlueNoise ? " blue-noise" : "", threads, t, scalar / t);
        }
        const double fresh = medianSeconds(
            repeats, [&] { (void)heightToEncodedNormals(height, s, Encoding::kRgb8); });
        std::printf("| meso central, rgb8, fresh | %d | %.4f | %.2f |\n", threads, fresh,
                    scalar / fresh);
    }
}

// --- normal2height --------------------------------------------------------------------------

void normalToHeightSpeed(bool quick) {
    const int size = quick ? 1024 : 4096;
    HeightToNormalSettings s;
    s.heightScaleTexels = 8;
    const Image normals = heightToNormals(realisticHeight(size), s);
    const int repeats = quick ? 1 : 3;
    std::printf("\n### normal2height, %d², excluding file I/O (median of %d)\n\n", size, repeats);
    std::printf("| method | threads | time (s) | ratio to 1 thread |\n|---|---:|---:|---:|\n");
    for (Integration method : {Integration::kFourier, Integration::kPoisson}) {
        NormalToHeightSettings settings;
        settings.method = method;
        double one = 0;
        for (int threads : {1, 2}) {
            ThreadLimit limit(threads);
            const double t =
                medianSeconds(repeats, [&] { (void)integrateNormals(normals, settings); });
            if (threads == 1) one = t;
            std::printf("| %s | %d | %.3f | %.2f |\n", toString(method), threads, t, one / t);
        }
    }
}

// --- whole run against nvcompress -----------------------------------------------------------

void wholeRunAgainstNvcompress(bool quick) {
    char self[4096] = {};
    const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
    const std::filesystem::path bin =
        std::filesystem::path(std::string(self, size_t(std::max<ssize_t>(n, 0)))).parent_path();
    const std::string meso = (bin / "meso").string();
    const auto dir =
        std::filesystem::temp_directory_path() / ("meso-bench-maps-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    const std::string input = (dir / "height2048.png").string();
    ImageWriteOptions options;
    options.bits = 8;
    (void)writeImage(input, realisticHeight(2048), options);
    const bool haveNvtt = std::system("command -v nvcompress >/dev/null 2>&1") == 0;
    const int repeats = quick ? 1 : 3;
    std::vector<RunTime> nv, me, startup;
    for (int i = 0; i < repeats; ++i) {
        startup.push_back(timeCommand("'" + meso + "' --version"));
        if (haveNvtt)
            nv.push_back(timeCommand("nvcompress -tonormal -rgb -repeat -nomips '" + input + "' '" +
                                     (dir / "nv.dds").string() + "'"));
        me.push_back(timeCommand("'" + meso + "' height2normal '" + input + "' -o '" +
                                 (dir / "meso.png").string() + "' --height-scale 8 --wrap repeat"));
    }
    const auto median = [](std::vector<RunTime> v, bool wall) {
        std::sort(v.begin(), v.end(), [&](const RunTime& a, const RunTime& b) {
            return wall ? a.wall < b.wall : a.cpu < b.cpu;
        });
        return wall ? v[v.size() / 2].wall : v[v.size() / 2].cpu;
    };
    std::printf(
        "\n### Whole run on a 2048² 8-bit height map (read PNG, convert, write), median of %d, "
        "runs alternated\n\n",
        repeats);
    std::printf("| tool | wall (s) | CPU user+sys (s) | wall ratio | CPU ratio "
                "|\n|---|---:|---:|---:|---:|\n");
    if (haveNvtt)
        std::printf(
            "| nvcompress -tonormal -rgb -repeat -nomips (DDS) | %.3f | %.3f | 1.00 | 1.00 |\n",
            median(nv, true), median(nv, false));
    else
        std::printf("| nvcompress: not installed (Debian libnvtt-bin) | – | – | – | – |\n");
    const double nvWall = haveNvtt ? median(nv, true) : 0, nvCpu = haveNvtt ? median(nv, false) : 0;
    std::printf("| meso height2normal (PNG rgb8) | %.3f | %.3f | %.2f× faster | %.2f× less |\n",
                median(me, true), median(me, false), haveNvtt ? nvWall / median(me, true) : 0.0,
                haveNvtt ? nvCpu / median(me, false) : 0.0);
    std::printf("| meso --version (start-up alone) | %.3f | %.3f | – | – |\n",
                median(startup, true), median(startup, false));
    std::filesystem::remove_all(dir);
}

} // namespace

int main(int argc, char** argv) {
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    std::printf("## bench_maps%s (hardware threads: %d)\n", quick ? " --quick" : "",
                activeThreadCount());
    encodingTable(quick);
    heightToNormalSpeed(quick);
    normalToHeightSpeed(quick);
    wholeRunAgainstNvcompress(quick);
    return 0;
}
