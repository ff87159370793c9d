// What meso's image reader process costs: each generated file (OpenEXR and TIFF, small to 4K)
// read into a float Image by OpenImageIO in this process (the baseline: meso's path before the
// reader) and through meso-image-reader (readImageThroughOiio, meso's path now), alternated, the
// best of `repeats` each. The reader's first start (spawn and OpenImageIO's libraries) is
// printed apart, beside the module's first load in this process. Prints one aligned line per
// file with the ratio reader / in-process.
//
//   ./build/bin/bench_image_read [repeats=5]
#include <meso/io/image/image_io.h>
#include <meso/io/image/oiio_backend.h>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace {

double secondsOf(const auto& work) {
    const auto start = std::chrono::steady_clock::now();
    work();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Case {
    std::string name;
    std::string file;
    int size, channels, bits;
};

meso::Image pattern(int size, int channels) {
    meso::Image image(size, size, channels);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            for (int c = 0; c < channels; ++c)
                image.pixel(x, y)[c] =
                    0.5f + 0.5f * std::sin(0.013f * float(x * (c + 1)) + 0.029f * float(y));
    return image;
}

std::string makeFile(const Case& c) {
    const std::string path =
        (std::filesystem::temp_directory_path() / ("meso-bench-read-" + c.file)).string();
    if (std::filesystem::exists(path)) return path;
    meso::ImageWriteOptions options;
    options.bits = c.bits;
    if (!meso::writeImage(path, pattern(c.size, c.channels), options).ok()) std::exit(1);
    return path;
}

void check(const meso::Result<meso::LoadedImage>& image, const std::string& path) {
    if (image) return;
    fmt::print(stderr, "cannot read {}: {}\n", path, image.error().message());
    std::exit(1);
}

} // namespace

int main(int argc, char** argv) {
    const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
    const std::vector<Case> cases = {
        {"exr half rgba 512", "512.exr", 512, 4, 16},
        {"exr half rgb 2048", "2048.exr", 2048, 3, 16},
        {"exr half rgba 4096", "4096.exr", 4096, 4, 16},
        {"exr float rgba 4096", "4096f.exr", 4096, 4, 32},
        {"tiff 16-bit rgb 4096", "4096.tif", 4096, 3, 16},
    };
    std::vector<std::string> paths;
    for (const Case& c : cases) paths.push_back(makeFile(c));
    const auto inProcess = [](const std::string& path) {
        const meso::Result<const meso::OiioBackend*> backend = meso::oiioBackend(path);
        if (!backend) std::exit(1);
        return (*backend)->readImage(path);
    };
    const double firstModule = secondsOf([&] { check(inProcess(paths[0]), paths[0]); });
    const double firstReader =
        secondsOf([&] { check(meso::readImageThroughOiio(paths[0]), paths[0]); });
    fmt::print("{:<24} in-process {:7.3f} s   reader {:7.3f} s   (module load / reader start)\n",
               "first read", firstModule, firstReader);
    for (size_t i = 0; i < cases.size(); ++i) {
        double direct = 1e30, isolated = 1e30;
        for (int r = 0; r < repeats; ++r) {
            direct = std::min(direct, secondsOf([&] { check(inProcess(paths[i]), paths[i]); }));
            isolated =
                std::min(isolated,
                         secondsOf([&] { check(meso::readImageThroughOiio(paths[i]), paths[i]); }));
        }
        fmt::print("{:<24} in-process {:7.3f} s   reader {:7.3f} s   ratio {:5.2f}x\n",
                   cases[i].name, direct, isolated, isolated / direct);
    }
}
