// PNG files without OpenImageIO: libpng decodes, and meso's own writer filters rows and
// deflates fixed strips of them in parallel (zlib), so the format artists exchange most costs
// neither OpenImageIO's start-up (its Debian build loads about 260 shared libraries) nor a
// single-threaded deflate. The output is a plain PNG any reader takes; its bytes depend only on
// the image and the options, never on the thread count.
#pragma once

#include <meso/io/image/image_io.h>

#include <string>

namespace meso {

// True if the file starts with the PNG signature (false for a missing or short file).
bool hasPngSignature(const std::string& path);

// Decodes a PNG of any colour type and bit depth (palette and bit depths under 8 expanded,
// tRNS turned into alpha, at most 4 channels) to linear float32 as stored: no gamma or sRGB
// curve is undone. `info` gets format "png", the file's bit depth, the colour tag the file
// states ("sRGB" for an sRGB chunk or gamma 1/2.2, "Linear" for gamma 1, else "" or
// "Gamma<g>"), and the "meso:<key>" text chunks as metadata.
// With `codes8`, an 8-bit file's samples go to `codes8` instead (image empty).
Result<LoadedImage> readPngFile(const std::string& path, bool codes8 = false);

struct PngWriteOptions {
    int bits = 8;                                // 8 or 16
    bool srgbTagged = false;                     // an sRGB chunk; otherwise gamma 1 (linear data)
    int compressionLevel = 3;                    // zlib level 1..9
    std::map<std::string, std::string> metadata; // written as "meso:<key>" text chunks
};

// Writes `image` (values in [0, 1], rounded to nearest and clamped; NaN gives 0) to `path` as it
// stands: the caller writes to a temporary name and renames (AtomicFile). Errors name
// `reportedPath`, the file the user asked for.
Status writePngFile(const std::string& path, const std::string& reportedPath, const Image& image,
                    const PngWriteOptions& options);

} // namespace meso
