// PNG files from other tools. Such a file's pixels are one zlib stream that must be inflated
// from its start (png_strips.h reads meso's own files, whose strips inflate apart), and each row
// must be unfiltered after the row above it. libpng does both a row at a time through zlib;
// here libdeflate inflates the whole stream at about twice zlib's speed, on a second thread
// while this one checks the chunks' CRCs and faults in the output's pages, and the rows are
// unfiltered in turn and copied out on every core.
//
// decodePngSingleStream() takes the common case: 8- or 16-bit grey, grey + alpha, RGB or RGBA,
// not interlaced, no palette and no tRNS; critical chunks IHDR, IDAT (one run), IEND; every
// chunk's CRC correct; a stream that inflates to exactly the image's filtered bytes with a correct
// Adler-32 and nothing after it. Ancillary chunks other than sRGB, gAMA and the text chunks are
// skipped, as libpng skips them. It declines (nullopt) for anything else, including damaged
// data, and the caller reads the file with libpng, which gives the error.
#pragma once

#include <meso/io/image/image_io.h>

#include <optional>
#include <span>

namespace meso {

// The image and what readPngFile reports (colour tag, "meso:" text metadata, bit depth); with
// `codes8`, an 8-bit file's samples go to `codes8` instead of `image`.
std::optional<LoadedImage> decodePngSingleStream(std::span<const unsigned char> file,
                                                 bool codes8 = false);

} // namespace meso
