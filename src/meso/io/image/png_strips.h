// PNG files meso writes are decodable in parallel. A PNG's pixels are one zlib stream, which
// a reader must inflate from the start, on one core: for a 2048² rgb8 map that is most of the
// time `meso convert` takes. meso's writer deflates strips of rows independently anyway, so it
// says so in a private chunk, "meST" (ancillary, private, unsafe to copy: an editor that rewrites
// the pixels drops it), placed before the first IDAT:
//
//   byte 0      version, 1
//   bytes 1..4  rows per strip, big-endian
//
// and lays the pixels out as that chunk promises: IDAT chunk i holds strip i, rows [i·n, i·n +
// n), deflated with no reference to earlier strips and ending on a byte boundary (a sync
// flush); the first IDAT starts with the zlib header and the last ends with the Adler-32 of all
// filtered bytes; the first row of every strip but the first is filtered with None or Sub,
// which need no row above. The file stays a plain PNG for every other reader.
//
// decodePngStrips() is the reader's side: given such a file it inflates, checks and unfilters
// the strips on all cores. It declines (nullopt) whenever the file is not exactly of that form,
// including damaged data, and the caller then reads it with libpng, which gives the error.
#pragma once

#include <meso/io/image/image_io.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace meso {

inline constexpr char kPngStripChunk[5] = "meST";

// The chunk's data for `rowsPerStrip`.
std::vector<unsigned char> pngStripChunkData(uint32_t rowsPerStrip);

// The image and what readPngFile reports of a file of the form above (colour tag, "meso:" text
// metadata, bit depth); nullopt when the file is anything else. With `codes8`, an 8-bit file's
// samples go to `codes8` instead of `image` (readPngFile's option).
std::optional<LoadedImage> decodePngStrips(std::span<const unsigned char> file,
                                           bool codes8 = false);

// An IHDR chunk's data (13 bytes) for the PNGs meso decodes itself: 8- or 16-bit grey, grey and
// alpha, RGB or RGBA, not interlaced, within kMaxImageSide and kMaxImageBytes as float32.
// nullopt for anything else (libpng reads those files).
struct PngHeader {
    uint32_t width = 0, height = 0;
    int bits = 8, channels = 0;
    size_t bytesPerPixel = 0, rowBytes = 0; // a row without its filter byte
};
std::optional<PngHeader> parsePngHeader(const unsigned char* ihdr);

// Undoes the PNG filter of one line in place (line[0] is the filter type, rowBytes bytes
// follow); `above` is the previous row's unfiltered bytes, or null for none (zeros). False for
// an unknown filter type.
bool unfilterPngLine(unsigned char* line, const unsigned char* above, size_t rowBytes, size_t bpp);

// One unfiltered row's samples (`in`, big-endian at 16 bits) into row y of `loaded`: its codes8
// as they are where `codes8`, else its image as floats in [0, 1].
void storePngRow(const unsigned char* in, size_t y, int bits, bool codes8, LoadedImage& loaded);

// The colour tag readPngFile reports for an sRGB chunk (`srgb`) or a gAMA value (0: none).
std::string pngColorTag(bool srgb, double gamma);

} // namespace meso
