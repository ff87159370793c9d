// PNG through libpng, meso's checks and meso's parallel strip decoder (png_strips.h: the
// seed meso_strips_rgb8.png has two strips), as floats and as 8-bit codes. The reader takes a
// path, so each input is written to one scratch file in the fuzzer's working folder first.
#include <meso/io/image/png_file.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const std::string path = "meso-fuzz-" + std::to_string(getpid()) + ".png";
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    (void)meso::readPngFile(path);
    (void)meso::readPngFile(path, true);
    return 0;
}
