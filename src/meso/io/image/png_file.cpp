#include <meso/io/image/png_file.h>

#include <meso/io/mapped_file.h>
#include <meso/io/image/png_single_stream.h>
#include <meso/io/image/png_strips.h>

#include <meso/core/huge_pages.h>
#include <meso/core/parallel.h>

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string_view>
#include <vector>

namespace meso {

namespace {

struct FileCloser {
    void operator()(FILE* f) const {
        if (f) std::fclose(f);
    }
};
using FilePtr = std::unique_ptr<FILE, FileCloser>;

std::string systemError() { return std::strerror(errno); }

// --- reading --------------------------------------------------------------------------------

// What the decoder hands back; it lives outside the function that calls setjmp, so a libpng
// error (a longjmp) leaves it in a defined state.
struct PngDecode {
    png_structp png = nullptr;
    png_infop info = nullptr;
    std::string error;
    int width = 0, height = 0, channels = 0, fileBits = 8, storedBits = 8;
    std::string colorTag;
    std::map<std::string, std::string> metadata;
    std::vector<unsigned char> pixels; // rows of storedBits samples, big-endian for 16
    std::vector<png_bytep> rows;

    ~PngDecode() {
        if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    }
};

void onPngError(png_structp png, png_const_charp message) {
    static_cast<PngDecode*>(png_get_error_ptr(png))->error = message;
    png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {} // benign (e.g. an unknown chunk)

void readText(PngDecode& d) {
    png_textp text = nullptr;
    int count = 0;
    png_get_text(d.png, d.info, &text, &count);
    for (int i = 0; i < count; ++i) {
        const std::string_view key = text[i].key;
        if (key.substr(0, 5) == "meso:")
            d.metadata[std::string(key.substr(5))] =
                std::string(text[i].text, text[i].text ? std::strlen(text[i].text) : 0);
    }
}

std::string colorTag(png_structp png, png_infop info) {
    int intent = 0;
    if (png_get_sRGB(png, info, &intent)) return "sRGB";
    double gamma = 0;
    if (!png_get_gAMA(png, info, &gamma) || gamma <= 0) return "";
    if (std::abs(gamma - 1.0) < 0.01) return "Linear";
    if (std::abs(gamma - 1.0 / 2.2) < 0.01) return "sRGB";
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "Gamma%.2g", 1.0 / gamma);
    return buffer;
}

// Returns false with d.error set when libpng refuses the file, or with d.error empty when
// meso's size limits refuse it (d.width/height tell which), before any pixel is decoded.
constexpr png_alloc_size_t kMaxChunkBytes = png_alloc_size_t(16) << 20;
constexpr png_uint_32 kMaxCachedChunks = 1000;
bool decode(FILE* file, PngDecode& d) {
    d.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &d, onPngError, onPngWarning);
    if (!d.png) return d.error = "out of memory", false;
    d.info = png_create_info_struct(d.png);
    if (!d.info) return d.error = "out of memory", false;
    if (setjmp(png_jmpbuf(d.png))) return false;
    png_init_io(d.png, file);
    png_set_user_limits(d.png, 0x7fffffff, 0x7fffffff); // meso's own limits follow
    // An ancillary chunk (text, ICC profile, unknown) may claim gigabytes in a small file;
    // libpng would allocate and clear all of it. meso keeps none that large.
    png_set_chunk_malloc_max(d.png, kMaxChunkBytes);
    png_set_chunk_cache_max(d.png, kMaxCachedChunks);
    png_read_info(d.png, d.info);
    d.width = int(png_get_image_width(d.png, d.info));
    d.height = int(png_get_image_height(d.png, d.info));
    d.fileBits = png_get_bit_depth(d.png, d.info);
    if (d.width > kMaxImageSide || d.height > kMaxImageSide) return false;
    const int type = png_get_color_type(d.png, d.info);
    if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(d.png);
    if (type == PNG_COLOR_TYPE_GRAY && d.fileBits < 8) png_set_expand_gray_1_2_4_to_8(d.png);
    if (png_get_valid(d.png, d.info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(d.png);
    png_set_interlace_handling(d.png);
    png_read_update_info(d.png, d.info);
    d.channels = png_get_channels(d.png, d.info);
    d.storedBits = png_get_bit_depth(d.png, d.info);
    d.colorTag = colorTag(d.png, d.info);
    const size_t rowBytes = png_get_rowbytes(d.png, d.info);
    if (uint64_t(d.width) * uint64_t(d.height) * uint64_t(std::min(d.channels, 4)) * 4u >
        kMaxImageBytes)
        return false;
    reserveHugePages(d.pixels, rowBytes * size_t(d.height));
    d.pixels.resize(rowBytes * size_t(d.height));
    d.rows.resize(size_t(d.height));
    for (int y = 0; y < d.height; ++y) d.rows[size_t(y)] = d.pixels.data() + rowBytes * size_t(y);
    png_read_image(d.png, d.rows.data());
    png_read_end(d.png, d.info); // text chunks may follow the pixels
    readText(d);
    return true;
}

// --- writing --------------------------------------------------------------------------------

constexpr size_t kStripBytes = size_t(256) << 10; // filtered bytes per independently deflated strip

void putU32(std::vector<unsigned char>& out, uint32_t v) {
    const unsigned char b[4] = {uint8_t(v >> 24), uint8_t(v >> 16), uint8_t(v >> 8), uint8_t(v)};
    out.insert(out.end(), b, b + 4);
}

void appendChunk(std::vector<unsigned char>& out, const char* type, const unsigned char* data,
                 size_t size) {
    putU32(out, uint32_t(size));
    const size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    if (size) out.insert(out.end(), data, data + size);
    putU32(out, uint32_t(crc32(0, out.data() + start, uInt(size + 4))));
}

// One chunk straight to the file: length, type, data, CRC.
bool writeChunk(FILE* file, const char* type, const std::vector<unsigned char>& data) {
    std::vector<unsigned char> header;
    putU32(header, uint32_t(data.size()));
    header.insert(header.end(), type, type + 4);
    uLong crc = crc32(0, header.data() + 4, 4);
    if (!data.empty()) crc = crc32(crc, data.data(), uInt(data.size()));
    std::vector<unsigned char> trailer;
    putU32(trailer, uint32_t(crc));
    return std::fwrite(header.data(), 1, 8, file) == 8 &&
           (data.empty() || std::fwrite(data.data(), 1, data.size(), file) == data.size()) &&
           std::fwrite(trailer.data(), 1, 4, file) == 4;
}

void appendText(std::vector<unsigned char>& out, const std::string& key, const std::string& value) {
    const bool ascii = std::all_of(value.begin(), value.end(),
                                   [](char c) { return c != 0 && (unsigned char)(c) < 0x80; });
    std::vector<unsigned char> data(key.begin(), key.end());
    data.push_back(0);
    if (!ascii) { // iTXt: uncompressed UTF-8, no language tag, no translated keyword
        const unsigned char header[4] = {0, 0, 0, 0};
        data.insert(data.end(), header, header + 4);
    }
    data.insert(data.end(), value.begin(), value.end());
    appendChunk(out, ascii ? "tEXt" : "iTXt", data.data(), data.size());
}

// The row's samples as stored: 8-bit codes, or 16-bit big-endian (quantizeUnorm8/16's rounding).
void quantizeRow(const float* values, size_t count, int bits, unsigned char* out) {
    if (bits == 8) {
        for (size_t i = 0; i < count; ++i) {
            const float v = values[i] > 0.0f ? std::min(values[i], 1.0f) : 0.0f; // NaN: 0
            out[i] = uint8_t(v * 255.0f + 0.5f);
        }
        return;
    }
    for (size_t i = 0; i < count; ++i) {
        const float v = values[i] > 0.0f ? std::min(values[i], 1.0f) : 0.0f;
        const uint16_t code = uint16_t(v * 65535.0f + 0.5f);
        out[2 * i] = uint8_t(code >> 8), out[2 * i + 1] = uint8_t(code);
    }
}

// The five PNG filters of one byte, x with its left (a), upper (b) and upper-left (c)
// neighbours. Branch-free, so that the row loops vectorize.
inline int paethPredictor(int a, int b, int c) {
    const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
    return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

inline int filterByte(int filter, int x, int a, int b, int c) {
    switch (filter) {
    case 0: return x;
    case 1: return x - a;
    case 2: return x - b;
    case 3: return x - ((a + b) >> 1);
    default: return x - paethPredictor(a, b, c);
    }
}

inline uint32_t cost(int v) { return uint32_t(std::abs(int(int8_t(uint8_t(v))))); }

// Filters one row with the filter whose output has the smallest sum of absolute signed bytes
// (the PNG specification's recommended heuristic). `row` and `above` start with `bpp` zero
// bytes (the left neighbours of the first pixel); `out` gets the filter byte, then the row.
void filterRow(const unsigned char* row, const unsigned char* above, size_t bytes, size_t bpp,
               bool startsStrip, unsigned char* out) {
    uint32_t sums[5] = {};
    for (size_t i = 0; i < bytes; ++i) {
        const int x = row[i + bpp], a = row[i], b = above[i + bpp], c = above[i];
        sums[0] += cost(x);
        sums[1] += cost(x - a);
        sums[2] += cost(x - b);
        sums[3] += cost(x - ((a + b) >> 1));
        sums[4] += cost(x - paethPredictor(a, b, c));
    }
    // A strip's first row may not refer to the row above (png_strips.h): None or Sub.
    const int filter = int(std::min_element(sums, sums + (startsStrip ? 2 : 5)) - sums);
    out[0] = uint8_t(filter);
    for (size_t i = 0; i < bytes; ++i)
        out[i + 1] = uint8_t(filterByte(filter, row[i + bpp], row[i], above[i + bpp], above[i]));
}

// Raw deflate of filtered[begin, end), ending on a byte boundary (sync flush) unless it is the
// last strip; so the strips concatenate into one stream. No strip refers to an earlier one
// (png_strips.h), which costs nothing here: run-length matches reach one pixel back at most.
bool deflateStrip(const unsigned char* filtered, size_t begin, size_t end, bool last, int level,
                  std::vector<unsigned char>& out) {
    z_stream z{};
    if (deflateInit2(&z, level, Z_DEFLATED, -15, 8, Z_RLE) != Z_OK) return false;
    out.resize(deflateBound(&z, uLong(end - begin)) + 16);
    z.next_in = const_cast<unsigned char*>(filtered + begin);
    z.avail_in = uInt(end - begin);
    z.next_out = out.data();
    z.avail_out = uInt(out.size());
    const int status = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
    const bool ok = last ? status == Z_STREAM_END : status == Z_OK && z.avail_in == 0;
    out.resize(out.size() - z.avail_out);
    deflateEnd(&z);
    return ok;
}

// Walks the chunk list before libpng does: a chunk that claims more bytes than the file has left
// (a damaged length, often gigabytes in a small file) is refused here, since libpng would
// allocate and clear the whole claimed length before finding the file too short.
// `strips` tells whether the file has meso's strip chunk (png_strips.h).
std::string checkChunkLengths(FILE* file, bool& strips) {
    strips = false;
    if (std::fseek(file, 0, SEEK_END) != 0) return {};
    const long size = std::ftell(file);
    long at = 8; // after the signature
    while (size >= 0 && at + 8 <= size) {
        unsigned char header[8];
        if (std::fseek(file, at, SEEK_SET) != 0 || std::fread(header, 1, 8, file) != 8) break;
        const long length = long(png_get_uint_32(header));
        if (length > size - at - 12)
            return "chunk '" + std::string(reinterpret_cast<const char*>(header + 4), 4) +
                   "' claims " + std::to_string(length) + " bytes, more than the file holds";
        if (std::memcmp(header + 4, "IEND", 4) == 0) break;
        strips |= std::memcmp(header + 4, kPngStripChunk, 4) == 0;
        at += 12 + length;
    }
    std::rewind(file);
    return {};
}

} // namespace

bool hasPngSignature(const std::string& path) {
    FilePtr file(std::fopen(path.c_str(), "rb"));
    unsigned char signature[8] = {};
    return file && std::fread(signature, 1, 8, file.get()) == 8 &&
           png_sig_cmp(signature, 0, 8) == 0;
}

Result<LoadedImage> readPngFile(const std::string& path, bool codes8) {
    FilePtr file(std::fopen(path.c_str(), "rb"));
    if (!file) return inputError(path, "cannot open: " + systemError());
    bool strips = false;
    if (const std::string bad = checkChunkLengths(file.get(), strips); !bad.empty())
        return inputError(path, "cannot read image: " + bad);
    // Written by meso: decoded on all cores; from another tool: inflated whole by libdeflate;
    // else (damaged, or a form those readers decline) by libpng below.
    // Mapped, not read: fresh pages to read into cost more than the copy on a VM.
    if (Result<MappedFile> mapped = MappedFile::open(path)) {
        const std::span<const char> bytes = mapped->bytes();
        const std::span<const unsigned char> data(
            reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
        if (std::optional<LoadedImage> loaded =
                strips ? decodePngStrips(data, codes8) : decodePngSingleStream(data, codes8))
            return std::move(*loaded);
    }
    PngDecode d;
    if (!decode(file.get(), d)) {
        if (!d.error.empty()) return inputError(path, "cannot read image: " + d.error);
        if (d.width > kMaxImageSide || d.height > kMaxImageSide)
            return inputError(path, "image is " + std::to_string(d.width) + "x" +
                                        std::to_string(d.height) + ", larger than 32768 on a side");
        return inputError(path, "image is larger than 4 GiB decoded");
    }
    if (d.width <= 0 || d.height <= 0) return inputError(path, "image has no pixels");
    LoadedImage loaded;
    loaded.info.format = "png";
    loaded.info.bitsPerChannel = d.fileBits;
    loaded.info.isFloat = false;
    loaded.info.colorSpaceTag = d.colorTag;
    loaded.info.metadata = std::move(d.metadata);
    const int channels = std::min(d.channels, 4);
    const size_t samplesPerRow = size_t(d.width) * size_t(d.channels);
    const int bits = d.storedBits;
    if (codes8 && bits == 8 && d.channels <= 4) {
        loaded.codes8 = CodeImage8(d.width, d.height, channels);
        parallelFor(size_t(d.height), 64, [&](size_t begin, size_t end) {
            for (size_t y = begin; y < end; ++y)
                std::memcpy(loaded.codes8.row(int(y)), d.rows[y], samplesPerRow);
        });
        return loaded;
    }
    loaded.image = Image(d.width, d.height, channels);
    parallelFor(size_t(d.height), 64, [&](size_t begin, size_t end) {
        for (size_t y = begin; y < end; ++y) {
            const unsigned char* in = d.rows[y];
            float* out = loaded.image.row(int(y)).data();
            for (size_t i = 0, x = 0; i < samplesPerRow; ++i) {
                if (int(i % size_t(d.channels)) >= channels) continue;
                out[x++] = bits == 16 ? dequantizeUnorm16(uint16_t(in[2 * i] << 8 | in[2 * i + 1]))
                                      : dequantizeUnorm8(in[i]);
            }
        }
    });
    return loaded;
}

Status writePngFile(const std::string& path, const std::string& reportedPath, const Image& image,
                    const PngWriteOptions& options) {
    if (options.bits != 8 && options.bits != 16)
        return outputError(reportedPath, "PNG holds 8 or 16 bits per channel");
    const int channels = image.channels();
    const size_t width = size_t(image.width()), height = size_t(image.height());
    const size_t bpp = size_t(channels) * size_t(options.bits / 8);
    const size_t rowBytes = width * bpp, lineBytes = rowBytes + 1;

    const size_t rowsPerStrip = std::max<size_t>(1, kStripBytes / lineBytes);
    // Quantize and filter every row (each chunk quantizes the row above its first one again).
    std::vector<unsigned char> filtered;
    reserveHugePages(filtered, lineBytes * height);
    filtered.resize(lineBytes * height);
    parallelFor(height, 32, [&](size_t begin, size_t end) {
        std::vector<unsigned char> above(bpp + rowBytes, 0), row(bpp + rowBytes, 0);
        const size_t samples = width * size_t(channels);
        if (begin > 0)
            quantizeRow(image.row(int(begin - 1)).data(), samples, options.bits,
                        above.data() + bpp);
        for (size_t y = begin; y < end; ++y) {
            quantizeRow(image.row(int(y)).data(), samples, options.bits, row.data() + bpp);
            filterRow(row.data(), above.data(), rowBytes, bpp, y > 0 && y % rowsPerStrip == 0,
                      filtered.data() + y * lineBytes);
            std::swap(row, above);
        }
    });

    // Deflate fixed strips (whole rows, about kStripBytes each) in parallel.
    const size_t stripCount = (height + rowsPerStrip - 1) / rowsPerStrip;
    std::vector<std::vector<unsigned char>> strips(stripCount);
    std::vector<uLong> adlers(stripCount);
    std::vector<char> failed(stripCount, 0);
    const int level = std::clamp(options.compressionLevel, 1, 9);
    parallelFor(stripCount, 1, [&](size_t begin, size_t end) {
        for (size_t s = begin; s < end; ++s) {
            const size_t from = s * rowsPerStrip * lineBytes;
            const size_t to = std::min(height, (s + 1) * rowsPerStrip) * lineBytes;
            failed[s] =
                !deflateStrip(filtered.data(), from, to, s + 1 == stripCount, level, strips[s]);
            adlers[s] = adler32(adler32(0, nullptr, 0), filtered.data() + from, uInt(to - from));
        }
    });
    if (std::find(failed.begin(), failed.end(), 1) != failed.end())
        return outputError(reportedPath, "cannot compress image");
    uLong adler = adlers[0];
    for (size_t s = 1; s < stripCount; ++s) {
        const size_t from = s * rowsPerStrip * lineBytes;
        const size_t to = std::min(height, (s + 1) * rowsPerStrip) * lineBytes;
        adler = adler32_combine(adler, adlers[s], z_off_t(to - from));
    }

    std::vector<unsigned char> head = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    const int colorType = channels == 1 ? 0 : channels == 2 ? 4 : channels == 3 ? 2 : 6;
    std::vector<unsigned char> ihdr;
    putU32(ihdr, uint32_t(width));
    putU32(ihdr, uint32_t(height));
    ihdr.insert(ihdr.end(), {uint8_t(options.bits), uint8_t(colorType), 0, 0, 0});
    appendChunk(head, "IHDR", ihdr.data(), ihdr.size());
    if (options.srgbTagged) {
        const unsigned char intent = 0; // perceptual
        appendChunk(head, "sRGB", &intent, 1);
    }
    std::vector<unsigned char> gamma;
    putU32(gamma, options.srgbTagged ? 45455u : 100000u);
    appendChunk(head, "gAMA", gamma.data(), gamma.size());
    appendText(head, "Software", "meso " MESO_VERSION);
    for (const auto& [key, value] : options.metadata) appendText(head, "meso:" + key, value);
    const std::vector<unsigned char> layout = pngStripChunkData(uint32_t(rowsPerStrip));
    appendChunk(head, kPngStripChunk, layout.data(), layout.size());

    // zlib header (32 KiB window, the level's FLEVEL, check bits) before the first strip, the
    // Adler-32 of all filtered bytes after the last.
    const unsigned char cmf = 0x78;
    const unsigned char flevel = level == 1 ? 0 : level < 6 ? 1 : level == 6 ? 2 : 3;
    unsigned char flg = uint8_t(flevel << 6);
    flg = uint8_t(flg + (31 - (cmf * 256 + flg) % 31) % 31);
    strips.front().insert(strips.front().begin(), {cmf, flg});
    putU32(strips.back(), uint32_t(adler));

    FilePtr file(std::fopen(path.c_str(), "wb"));
    if (!file) return outputError(reportedPath, "cannot open for writing: " + systemError());
    bool ok = std::fwrite(head.data(), 1, head.size(), file.get()) == head.size();
    for (const auto& strip : strips) ok = ok && writeChunk(file.get(), "IDAT", strip);
    ok = ok && writeChunk(file.get(), "IEND", {});
    ok = (std::fclose(file.release()) == 0) && ok;
    if (!ok) return outputError(reportedPath, "cannot write image: " + systemError());
    return {};
}

} // namespace meso
