#include <meso/io/image/png_strips.h>

#include <meso/core/huge_pages.h>
#include <meso/core/parallel.h>

#include <zlib.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

namespace meso {

namespace {

uint32_t u32(const unsigned char* p) {
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

struct Chunk {
    std::string_view type;
    const unsigned char* data;
    uint32_t size;
    uint32_t crc; // as stored
};

bool crcMatches(const Chunk& c) {
    uLong crc = crc32(0, reinterpret_cast<const Bytef*>(c.type.data()), 4);
    crc = crc32(crc, c.data, uInt(c.size));
    return uint32_t(crc) == c.crc;
}

// Inflates one strip's raw deflate data into exactly `out.size()` bytes; `last` strips end the
// stream, the others a sync flush.
bool inflateStrip(std::span<const unsigned char> in, std::span<unsigned char> out, bool last) {
    z_stream z{};
    if (inflateInit2(&z, -15) != Z_OK) return false;
    unsigned char spare = 0; // room for one byte too many: a longer strip is refused
    z.next_in = const_cast<Bytef*>(in.data());
    z.avail_in = uInt(in.size());
    z.next_out = out.data();
    z.avail_out = uInt(out.size());
    int status = inflate(&z, Z_SYNC_FLUSH);
    if (status == Z_OK && z.avail_out == 0 && z.avail_in > 0) { // the flush's empty block
        z.next_out = &spare;
        z.avail_out = 1;
        status = inflate(&z, Z_SYNC_FLUSH);
    }
    const bool ok = z.total_out == out.size() && z.avail_in == 0 &&
                    (last ? status == Z_STREAM_END : status == Z_OK || status == Z_BUF_ERROR);
    inflateEnd(&z);
    return ok;
}

} // namespace

std::string pngColorTag(bool srgb, double gamma) {
    if (srgb) return "sRGB";
    if (gamma <= 0) return "";
    if (std::abs(gamma - 1.0) < 0.01) return "Linear";
    if (std::abs(gamma - 1.0 / 2.2) < 0.01) return "sRGB";
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "Gamma%.2g", 1.0 / gamma);
    return buffer;
}

// The PNG specification's predictor, branch-free (its choices are data-dependent coin flips
// that a branch predictor loses): masks pick a over b and then the better of them over c.
static inline int paeth(int a, int b, int c) {
    const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
    const int takeB = -int(pb < pa); // all ones where b is nearer than a
    const int ab = (a & ~takeB) | (b & takeB), pab = (pa & ~takeB) | (pb & takeB);
    const int takeC = -int(pc < pab);
    return (ab & ~takeC) | (c & takeC);
}

std::optional<PngHeader> parsePngHeader(const unsigned char* ihdr) {
    const auto u32 = [](const unsigned char* p) {
        return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
    };
    PngHeader h;
    h.width = u32(ihdr);
    h.height = u32(ihdr + 4);
    h.bits = ihdr[8];
    const int colorType = ihdr[9];
    h.channels = colorType == 0   ? 1
                 : colorType == 4 ? 2
                 : colorType == 2 ? 3
                 : colorType == 6 ? 4
                                  : 0;
    if (h.width == 0 || h.height == 0 || h.width > uint32_t(kMaxImageSide) ||
        h.height > uint32_t(kMaxImageSide) || (h.bits != 8 && h.bits != 16) || h.channels == 0 ||
        ihdr[10] != 0 || ihdr[11] != 0 || ihdr[12] != 0)
        return std::nullopt;
    if (uint64_t(h.width) * h.height * uint64_t(h.channels) * 4u > kMaxImageBytes)
        return std::nullopt;
    h.bytesPerPixel = size_t(h.channels) * size_t(h.bits / 8);
    h.rowBytes = size_t(h.width) * h.bytesPerPixel;
    return h;
}

#if defined(__SSE2__)
namespace {

// A pixel's bytes in a register, loaded and stored in whole words: a memcpy of 3 or 6 bytes
// goes through the stack, and the wide reload that follows the narrow stores stalls.
template <size_t n>
uint64_t pixelBytes(const unsigned char* p) {
    uint32_t low = 0;
    uint16_t high = 0;
    if constexpr (n == 8) {
        uint64_t v;
        std::memcpy(&v, p, 8);
        return v;
    } else if constexpr (n == 4) {
        std::memcpy(&low, p, 4);
        return low;
    } else if constexpr (n == 3) {
        std::memcpy(&high, p, 2);
        return high | uint64_t(p[2]) << 16;
    } else {
        std::memcpy(&low, p, 4);
        std::memcpy(&high, p + 4, 2);
        return low | uint64_t(high) << 32;
    }
}

template <size_t n>
void storePixelBytes(unsigned char* p, uint64_t v) {
    if constexpr (n == 8) {
        std::memcpy(p, &v, 8);
    } else if constexpr (n == 4) {
        const uint32_t low = uint32_t(v);
        std::memcpy(p, &low, 4);
    } else if constexpr (n == 3) {
        const uint16_t low = uint16_t(v);
        std::memcpy(p, &low, 2);
        p[2] = uint8_t(v >> 16);
    } else {
        const uint32_t low = uint32_t(v);
        const uint16_t high = uint16_t(v >> 32);
        std::memcpy(p, &low, 4);
        std::memcpy(p + 4, &high, 2);
    }
}

// Sub, Average and Paeth rows of 3, 4, 6 or 8 bytes a pixel, a pixel at a time: each pixel
// needs the one to its left, but its bytes are independent, so they go side by side in 16-bit
// lanes. About 1.25x the byte loop on Paeth rows of RGB; unfiltering is serial and follows the
// inflate in a single-stream read (png_single_stream.h).
template <int kFilter, size_t bpp>
void unfilterPixels(unsigned char* row, const unsigned char* above, size_t rowBytes) {
    const __m128i zero = _mm_setzero_si128();
    const auto load = [&](const unsigned char* p) {
        return _mm_unpacklo_epi8(_mm_cvtsi64_si128(int64_t(pixelBytes<bpp>(p))), zero);
    };
    const auto absolute = [&](__m128i v) { return _mm_max_epi16(v, _mm_sub_epi16(zero, v)); };
    const auto pick = [](__m128i whereZero, __m128i whereOnes, __m128i mask) {
        return _mm_or_si128(_mm_andnot_si128(mask, whereZero), _mm_and_si128(mask, whereOnes));
    };
    __m128i a = load(row), c = kFilter == 1 ? zero : load(above);
    for (size_t i = bpp; i < rowBytes; i += bpp) {
        const __m128i x = load(row + i);
        __m128i predicted;
        __m128i b = zero;
        if constexpr (kFilter == 1) {
            predicted = a;
        } else if constexpr (kFilter == 3) {
            b = load(above + i);
            predicted = _mm_srli_epi16(_mm_add_epi16(a, b), 1);
        } else { // as paeth() below, lane by lane
            b = load(above + i);
            const __m128i bc = _mm_sub_epi16(b, c), ac = _mm_sub_epi16(a, c);
            const __m128i pa = absolute(bc), pb = absolute(ac),
                          pc = absolute(_mm_add_epi16(bc, ac));
            const __m128i takeB = _mm_cmplt_epi16(pb, pa);
            const __m128i ab = pick(a, b, takeB), pab = _mm_min_epi16(pa, pb);
            predicted = pick(ab, c, _mm_cmplt_epi16(pc, pab));
        }
        a = _mm_and_si128(_mm_add_epi16(x, predicted), _mm_set1_epi16(0xff));
        storePixelBytes<bpp>(row + i, uint64_t(_mm_cvtsi128_si64(_mm_packus_epi16(a, zero))));
        c = b;
    }
}

// The sizes of 8- and 16-bit RGB and RGBA pixels, each with its own fixed-size loads.
template <int kFilter>
bool unfilterPixelsOfSize(unsigned char* row, const unsigned char* above, size_t rowBytes,
                          size_t bpp) {
    switch (bpp) {
    case 3: return unfilterPixels<kFilter, 3>(row, above, rowBytes), true;
    case 4: return unfilterPixels<kFilter, 4>(row, above, rowBytes), true;
    case 6: return unfilterPixels<kFilter, 6>(row, above, rowBytes), true;
    case 8: return unfilterPixels<kFilter, 8>(row, above, rowBytes), true;
    default: return false;
    }
}

} // namespace
#endif

bool unfilterPngLine(unsigned char* line, const unsigned char* above, size_t rowBytes, size_t bpp) {
    unsigned char* row = line + 1;
    const int filter = line[0];
    if (filter > 4) return false;
    if (filter == 0 || (filter == 2 && !above)) return true;
    if (filter == 1 || (filter == 4 && !above)) { // Paeth with no row above is Sub
#if defined(__SSE2__)
        if (unfilterPixelsOfSize<1>(row, nullptr, rowBytes, bpp)) return true;
#endif
        for (size_t i = bpp; i < rowBytes; ++i) row[i] = uint8_t(row[i] + row[i - bpp]);
        return true;
    }
    if (filter == 2) {
        for (size_t i = 0; i < rowBytes; ++i) row[i] = uint8_t(row[i] + above[i]);
        return true;
    }
    // The first pixel has no left neighbour; the rest run without per-byte bounds checks.
    const size_t first = std::min(bpp, rowBytes);
    if (filter == 3) {
        for (size_t i = 0; i < first; ++i) row[i] = uint8_t(row[i] + ((above ? above[i] : 0) >> 1));
#if defined(__SSE2__)
        if (above && unfilterPixelsOfSize<3>(row, above, rowBytes, bpp)) return true;
#endif
        if (above)
            for (size_t i = bpp; i < rowBytes; ++i)
                row[i] = uint8_t(row[i] + ((row[i - bpp] + above[i]) >> 1));
        else
            for (size_t i = bpp; i < rowBytes; ++i) row[i] = uint8_t(row[i] + (row[i - bpp] >> 1));
        return true;
    }
    for (size_t i = 0; i < first; ++i) row[i] = uint8_t(row[i] + above[i]); // Paeth of (0, b, 0)
#if defined(__SSE2__)
    if (unfilterPixelsOfSize<4>(row, above, rowBytes, bpp)) return true;
#endif
    for (size_t i = bpp; i < rowBytes; ++i)
        row[i] = uint8_t(row[i] + paeth(row[i - bpp], above[i], above[i - bpp]));
    return true;
}

void storePngRow(const unsigned char* in, size_t y, int bits, bool codes8, LoadedImage& loaded) {
    if (codes8) {
        const CodeImage8& codes = loaded.codes8;
        std::memcpy(loaded.codes8.row(int(y)), in,
                    size_t(codes.width()) * size_t(codes.channels()));
        return;
    }
    const std::span<float> pixels = loaded.image.row(int(y));
    if (bits == 8)
        for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = dequantizeUnorm8(in[i]);
    else
        for (size_t i = 0; i < pixels.size(); ++i)
            pixels[i] = dequantizeUnorm16(uint16_t(in[2 * i] << 8 | in[2 * i + 1]));
}

std::vector<unsigned char> pngStripChunkData(uint32_t rowsPerStrip) {
    return {1, uint8_t(rowsPerStrip >> 24), uint8_t(rowsPerStrip >> 16), uint8_t(rowsPerStrip >> 8),
            uint8_t(rowsPerStrip)};
}

std::optional<LoadedImage> decodePngStrips(std::span<const unsigned char> file, bool codes8) {
    static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (file.size() < 8 || std::memcmp(file.data(), kSignature, 8) != 0) return std::nullopt;
    // Walk the chunks: only those meso writes, IDATs in one run, the strip chunk before them.
    std::vector<Chunk> strips;
    const unsigned char* ihdr = nullptr;
    uint32_t rowsPerStrip = 0;
    bool srgb = false, ended = false;
    double gamma = 0;
    LoadedImage loaded;
    for (size_t at = 8; !ended;) {
        if (file.size() - at < 12) return std::nullopt;
        const uint32_t size = u32(file.data() + at);
        if (size > file.size() - at - 12) return std::nullopt;
        const Chunk c{std::string_view(reinterpret_cast<const char*>(file.data() + at + 4), 4),
                      file.data() + at + 8, size, u32(file.data() + at + 8 + size)};
        at += 12 + size;
        const bool first = ihdr == nullptr;
        if (first != (c.type == "IHDR")) return std::nullopt;
        if (c.type == "IDAT") {
            if (rowsPerStrip == 0) return std::nullopt; // no strip chunk before the pixels
            if (!strips.empty() && strips.back().data + strips.back().size + 12 != c.data)
                return std::nullopt; // IDATs not in one run
            strips.push_back(c);
            continue; // CRCs checked in parallel below
        }
        if (!crcMatches(c)) return std::nullopt;
        if (c.type == "IHDR") {
            if (size != 13) return std::nullopt;
            ihdr = c.data;
        } else if (c.type == kPngStripChunk) {
            if (size != 5 || c.data[0] != 1 || !strips.empty()) return std::nullopt;
            rowsPerStrip = u32(c.data + 1);
        } else if (c.type == "sRGB") {
            srgb = true;
        } else if (c.type == "gAMA") {
            if (size != 4) return std::nullopt;
            gamma = double(u32(c.data)) / 100000.0;
        } else if (c.type == "tEXt") {
            const std::string_view text(reinterpret_cast<const char*>(c.data), size);
            const size_t zero = text.find('\0');
            if (zero == std::string_view::npos) return std::nullopt;
            if (text.substr(0, 5) == "meso:")
                loaded.info.metadata[std::string(text.substr(5, zero - 5))] =
                    std::string(text.substr(zero + 1));
        } else if (c.type == "iTXt") {
            // meso writes uncompressed UTF-8 with no language or translated keyword.
            const std::string_view text(reinterpret_cast<const char*>(c.data), size);
            const size_t zero = text.find('\0');
            if (zero == std::string_view::npos || text.size() < zero + 5 ||
                text.substr(zero + 1, 4) != std::string_view("\0\0\0\0", 4))
                return std::nullopt;
            if (text.substr(0, 5) == "meso:")
                loaded.info.metadata[std::string(text.substr(5, zero - 5))] =
                    std::string(text.substr(zero + 5));
        } else if (c.type == "IEND") {
            ended = true;
        } else {
            return std::nullopt; // a chunk meso does not write: libpng reads the file
        }
    }
    if (!ihdr || strips.empty()) return std::nullopt;
    const std::optional<PngHeader> header = parsePngHeader(ihdr);
    if (!header) return std::nullopt;
    const uint32_t width = header->width, height = header->height;
    const int bits = header->bits, channels = header->channels;
    const size_t bpp = header->bytesPerPixel, rowBytes = header->rowBytes, lineBytes = rowBytes + 1;
    if (size_t(height + rowsPerStrip - 1) / rowsPerStrip != strips.size()) return std::nullopt;

    // The zlib header before the first strip, the Adler-32 after the last.
    std::vector<std::span<const unsigned char>> deflated(strips.size());
    for (size_t s = 0; s < strips.size(); ++s) deflated[s] = {strips[s].data, strips[s].size};
    if (deflated.front().size() < 2 || deflated.back().size() < 4 + (strips.size() == 1 ? 2 : 0))
        return std::nullopt;
    const unsigned char cmf = deflated.front()[0], flg = deflated.front()[1];
    if ((cmf & 0x0f) != 8 || (cmf >> 4) > 7 || (cmf * 256 + flg) % 31 != 0 || (flg & 0x20))
        return std::nullopt;
    const uint32_t storedAdler = u32(deflated.back().data() + deflated.back().size() - 4);
    deflated.front() = deflated.front().subspan(2);
    deflated.back() = deflated.back().first(deflated.back().size() - 4);

    codes8 = codes8 && bits == 8;
    if (codes8)
        loaded.codes8 = CodeImage8(int(width), int(height), channels);
    else
        loaded.image = Image(int(width), int(height), channels);
    std::vector<uLong> adlers(strips.size());
    std::vector<char> good(strips.size(), 0);
    const auto stripRows = [&](size_t s) {
        const size_t begin = s * rowsPerStrip;
        return std::pair(begin, std::min<size_t>(height, begin + rowsPerStrip));
    };
    parallelFor(strips.size(), 1, [&](size_t first, size_t last) {
        for (size_t s = first; s < last; ++s) {
            const auto [begin, end] = stripRows(s);
            // One strip's filtered lines at a time: a quarter megabyte that stays in the cache.
            std::vector<unsigned char> out((end - begin) * lineBytes);
            if (!crcMatches(strips[s]) || !inflateStrip(deflated[s], out, s + 1 == strips.size()))
                continue;
            adlers[s] = adler32(adler32(0, nullptr, 0), out.data(), uInt(out.size()));
            // Unfilter and convert to floats; the first row needs none above (see header).
            bool ok = true;
            for (size_t y = begin; y < end && ok; ++y) {
                unsigned char* line = out.data() + (y - begin) * lineBytes;
                const unsigned char* above = y == begin ? nullptr : line - lineBytes + 1;
                ok = (y != begin || s == 0 || line[0] <= 1) &&
                     unfilterPngLine(line, above, rowBytes, bpp);
                storePngRow(line + 1, y, bits, codes8, loaded);
            }
            good[s] = ok;
        }
    });
    uLong adler = adlers[0];
    for (size_t s = 0; s < strips.size(); ++s) {
        if (!good[s]) return std::nullopt;
        if (s > 0) {
            const auto [begin, end] = stripRows(s);
            adler = adler32_combine(adler, adlers[s], z_off_t((end - begin) * lineBytes));
        }
    }
    if (uint32_t(adler) != storedAdler) return std::nullopt;
    loaded.info.format = "png";
    loaded.info.bitsPerChannel = bits;
    loaded.info.isFloat = false;
    loaded.info.colorSpaceTag = pngColorTag(srgb, gamma);
    return loaded;
}

} // namespace meso
