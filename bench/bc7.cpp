// BC7 encoders side by side in one run: the first, mode-6-only encoder (the baseline) and the
// full encoder at each quality level, on the colour images named on the command line. Per image
// and encoder: PSNR over RGB and over RGBA of the decoded blocks against the source's 8-bit codes,
// and the speed in Mpix/s on one core (every block encoded on this thread, timed by the thread's
// CPU clock so that other work on the machine does not count; median of --repeats),
// with the gain in dB and the speed ratio to the baseline. Float images (.exr, .hdr) are clamped
// to [0, 1] and given the sRGB curve first, as a texture made from them would be. "exact": no
// error at all. The last rows pool the squared errors and the times of all images.
//
//   build/bin/bench_bc7 [--repeats R] IMAGE...
//   bench/bc7_images.sh (bakes meso's own base-colour maps, then runs this on them and others)
#include <meso/io/image/image_io.h>
#include <meso/maps/block_compression.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

using namespace meso;

namespace {

struct Encoder {
    const char* name;
    void (*encode)(const float rgba[64], uint8_t out[16], int rows);
};

const Encoder kEncoders[] = {
    {"mode 6 only", [](const float* rgba, uint8_t* out, int) { encodeBc7Mode6Block(rgba, out); }},
    {"fast", [](const float* rgba, uint8_t* out,
                int rows) { encodeBc7Block(rgba, out, Bc7Quality::kFast, rows); }},
    {"default", [](const float* rgba, uint8_t* out,
                   int rows) { encodeBc7Block(rgba, out, Bc7Quality::kDefault, rows); }},
    {"slow", [](const float* rgba, uint8_t* out,
                int rows) { encodeBc7Block(rgba, out, Bc7Quality::kSlow, rows); }},
};
constexpr int kEncoderCount = int(std::size(kEncoders));

// RGBA codes / 255 of the image: grey fills RGB, a missing alpha is 1.
std::vector<float> rgbaCodes(const Image& image, bool hdr) {
    std::vector<float> out(image.pixelCount() * 4);
    const int c = image.channels();
    for (size_t i = 0; i < image.pixelCount(); ++i)
        for (int k = 0; k < 4; ++k) {
            float v = k < 3    ? image.data()[i * size_t(c) + size_t(c < 3 ? 0 : k)]
                      : c == 4 ? image.data()[i * 4 + 3]
                      : c == 2 ? image.data()[i * 2 + 1]
                               : 1.0f;
            v = std::clamp(v, 0.0f, 1.0f);
            if (hdr && k < 3)
                v = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;
            out[i * 4 + size_t(k)] = std::round(v * 255.0f) / 255.0f;
        }
    return out;
}

struct Run {
    BlockImage blocks;
    double seconds = 0;
};

Run encodeOnOneCore(const std::vector<float>& rgba, int w, int h, const Encoder& encoder) {
    Run run;
    run.blocks.format = BlockFormat::kBc7;
    run.blocks.width = w, run.blocks.height = h;
    run.blocks.bytes.resize(blockLevelBytes(BlockFormat::kBc7, w, h));
    timespec start{}, end{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &start);
    const int wide = run.blocks.blocksWide();
    for (int by = 0; by < run.blocks.blocksHigh(); ++by)
        for (int bx = 0; bx < wide; ++bx) {
            float block[64];
            for (int t = 0; t < 16; ++t) {
                const int x = std::min(bx * 4 + t % 4, w - 1), y = std::min(by * 4 + t / 4, h - 1);
                for (int k = 0; k < 4; ++k)
                    block[4 * t + k] = rgba[(size_t(y) * size_t(w) + size_t(x)) * 4 + size_t(k)];
            }
            encoder.encode(block, &run.blocks.bytes[(size_t(by) * size_t(wide) + size_t(bx)) * 16],
                           std::min(h, 4));
        }
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &end);
    run.seconds = double(end.tv_sec - start.tv_sec) + 1e-9 * double(end.tv_nsec - start.tv_nsec);
    return run;
}

// Squared error sums (in units of 1/255²) over RGB and over alpha, and the texel count.
struct ErrorSums {
    double rgb = 0, alpha = 0;
    size_t texels = 0;
    double psnrRgb() const {
        return 10 * std::log10(255.0 * 255.0 * 3 * double(texels) / std::max(rgb, 1e-9));
    }
    double psnrRgba() const {
        return 10 * std::log10(255.0 * 255.0 * 4 * double(texels) / std::max(rgb + alpha, 1e-9));
    }
    void add(const ErrorSums& o) { rgb += o.rgb, alpha += o.alpha, texels += o.texels; }
};

ErrorSums errors(const std::vector<float>& rgba, const BlockImage& blocks) {
    const Image out = *decodeBlocks(blocks);
    ErrorSums e;
    e.texels = out.pixelCount();
    for (size_t i = 0; i < out.pixelCount(); ++i)
        for (int k = 0; k < 4; ++k) {
            const double d =
                (double(rgba[i * 4 + size_t(k)]) - out.data()[i * 4 + size_t(k)]) * 255;
            (k < 3 ? e.rgb : e.alpha) += d * d;
        }
    return e;
}

} // namespace

int main(int argc, char** argv) {
    int repeats = 1;
    std::vector<std::string> paths;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--repeats" && i + 1 < argc)
            repeats = std::max(1, std::atoi(argv[++i]));
        else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "usage: bench_bc7 [--repeats R] IMAGE...\n");
            return 2;
        } else
            paths.push_back(a);
    }
    if (paths.empty()) {
        std::fprintf(stderr, "usage: bench_bc7 [--repeats R] IMAGE...\n");
        return 2;
    }
    std::printf("%-28s %-12s %9s %9s %8s %8s %9s\n", "image", "encoder", "RGB dB", "RGBA dB",
                "gain dB", "Mpix/s", "speed");
    std::printf("%-28s %-12s %9s %9s %8s %8s %9s\n", "", "", "", "", "(RGB)", "(1 core)",
                "(ratio)");
    ErrorSums pooled[kEncoderCount];
    double seconds[kEncoderCount] = {};
    double pixels = 0;
    // PSNR as text: "exact" where there is no error.
    const auto db = [](double sum, double psnr) {
        char text[16];
        std::snprintf(text, sizeof text, sum > 0 ? "%.2f" : "exact", psnr);
        return std::string(text);
    };
    const auto row = [&](const std::string& name, int e, const ErrorSums& err,
                         const ErrorSums& base, double mpix, double speed) {
        const std::string gain =
            err.rgb > 0 && base.rgb > 0 ? db(1, err.psnrRgb() - base.psnrRgb()) : "-";
        std::printf("%-28s %-12s %9s %9s %8s %8.3f %8.3fx\n", name.substr(0, 28).c_str(),
                    kEncoders[e].name, db(err.rgb, err.psnrRgb()).c_str(),
                    db(err.rgb + err.alpha, err.psnrRgba()).c_str(),
                    (gain == "-" || gain[0] == '-' ? gain : "+" + gain).c_str(), mpix, speed);
    };
    for (const std::string& path : paths) {
        Result<LoadedImage> loaded = readImage(path);
        if (!loaded) {
            std::fprintf(stderr, "error: %s\n", loaded.error().message().c_str());
            return 3;
        }
        const std::string ext = std::filesystem::path(path).extension().string();
        const bool hdr = ext == ".exr" || ext == ".hdr";
        const Image& image = loaded->image;
        const std::vector<float> rgba = rgbaCodes(image, hdr);
        const int w = image.width(), h = image.height();
        pixels += double(w) * h;
        ErrorSums base;
        double baseSeconds = 0;
        const std::string name = std::filesystem::path(path).filename().string();
        for (int e = 0; e < kEncoderCount; ++e) {
            std::vector<double> times;
            Run run;
            for (int r = 0; r < repeats; ++r) {
                run = encodeOnOneCore(rgba, w, h, kEncoders[e]);
                times.push_back(run.seconds);
            }
            std::sort(times.begin(), times.end());
            const double t = times[times.size() / 2];
            const ErrorSums err = errors(rgba, run.blocks);
            if (e == 0) base = err, baseSeconds = t;
            pooled[e].add(err);
            seconds[e] += t;
            row(name, e, err, base, double(w) * h / t / 1e6, baseSeconds / t);
        }
    }
    for (int e = 0; e < kEncoderCount; ++e)
        row("all images (pooled)", e, pooled[e], pooled[0], pixels / seconds[e] / 1e6,
            seconds[0] / seconds[e]);
    return 0;
}
