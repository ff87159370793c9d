// The formats meso reads through OpenImageIO (TIFF, OpenEXR, TGA, Radiance HDR, JPEG), through
// readImage as `meso info` and `meso convert` call it, so that meso's own checks (sizes, depth,
// NaN) are fuzzed with OpenImageIO's readers. The first byte picks the extension, and with it
// the reader OpenImageIO tries first; the rest is the file.
#include <meso/io/image/image_io.h>
#include <meso/io/image/oiio_backend.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

// The module's source is linked into this program (tests/fuzz/CMakeLists.txt); this reference
// keeps it, and oiio_backend.cpp then reads through it without loading meso_oiio.so.
extern "C" const meso::OiioBackend* meso_oiio_backend();
static const meso::OiioBackend* const kLinkedBackend = meso_oiio_backend();

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const char* kExtensions[] = {".tif", ".exr", ".tga", ".hdr", ".jpg"};
    constexpr size_t kCount = sizeof kExtensions / sizeof *kExtensions;
    if (size < 1) return 0;
    const std::string path =
        "meso-fuzz-" + std::to_string(getpid()) + kExtensions[data[0] % kCount];
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
    // kSrgb: integer files also go through the sRGB decode that albedo maps take.
    (void)meso::readImage(path, data[0] / kCount % 2 ? meso::ColorSpace::kSrgb
                                                     : meso::ColorSpace::kLinear);
    std::remove(path.c_str());
    return 0;
}
