#include <meso/io/image/png_single_stream.h>

#include <meso/core/huge_pages.h>
#include <meso/core/parallel.h>
#include <meso/io/image/png_strips.h>

#include <libdeflate.h>
#include <zlib.h>

#include <atomic>
#include <cstring>
#include <memory>
#include <string_view>
#include <thread>
#include <vector>

namespace meso {

namespace {

uint32_t u32(const unsigned char* p) {
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

bool crcMatches(const unsigned char* typeAndData, uint32_t size, uint32_t stored) {
    return uint32_t(crc32(0, typeAndData, uInt(size + 4))) == stored;
}

// The zlib stream of `idats` (header, deflate data, Adler-32) into exactly `out`: true where it
// fills `out`, its Adler-32 matches and no byte follows it.
bool inflateStream(const std::vector<std::span<const unsigned char>>& idats,
                   std::span<unsigned char> out) {
    // libdeflate takes the stream whole: one IDAT's data is used in place, several are joined.
    std::vector<unsigned char, ZeroedPageAllocator<unsigned char>> joined;
    std::span<const unsigned char> stream = idats.front();
    if (idats.size() > 1) {
        size_t total = 0;
        for (const std::span<const unsigned char>& idat : idats) total += idat.size();
        joined.resize(total);
        size_t at = 0;
        for (const std::span<const unsigned char>& idat : idats) {
            std::memcpy(joined.data() + at, idat.data(), idat.size());
            at += idat.size();
        }
        stream = joined;
    }
    const std::unique_ptr<libdeflate_decompressor, decltype(&libdeflate_free_decompressor)>
        inflater(libdeflate_alloc_decompressor(), &libdeflate_free_decompressor);
    if (!inflater) return false;
    size_t inBytes = 0, outBytes = 0;
    const libdeflate_result result = libdeflate_zlib_decompress_ex(
        inflater.get(), stream.data(), stream.size(), out.data(), out.size(), &inBytes, &outBytes);
    return result == LIBDEFLATE_SUCCESS && inBytes == stream.size() && outBytes == out.size();
}

} // namespace

std::optional<LoadedImage> decodePngSingleStream(std::span<const unsigned char> file, bool codes8) {
    static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (file.size() < 8 || std::memcmp(file.data(), kSignature, 8) != 0) return std::nullopt;
    std::vector<std::span<const unsigned char>> idats;
    const unsigned char* ihdr = nullptr;
    bool srgb = false, ended = false, idatRunOver = false;
    double gamma = 0;
    LoadedImage loaded;
    for (size_t at = 8; !ended;) {
        if (file.size() - at < 12) return std::nullopt;
        const uint32_t size = u32(file.data() + at);
        if (size > file.size() - at - 12) return std::nullopt;
        const unsigned char* typeAndData = file.data() + at + 4;
        const std::string_view type(reinterpret_cast<const char*>(typeAndData), 4);
        const unsigned char* data = typeAndData + 4;
        at += 12 + size;
        if ((ihdr == nullptr) != (type == "IHDR")) return std::nullopt;
        if (type == "IDAT") {
            // Its CRC is checked below, while the stream inflates on another thread.
            if (idatRunOver) return std::nullopt;
            idats.push_back({data, size});
            continue;
        }
        if (!crcMatches(typeAndData, size, u32(data + size))) return std::nullopt;
        if (!idats.empty()) idatRunOver = true;
        if (type == "IHDR") {
            if (size != 13) return std::nullopt;
            ihdr = data;
        } else if (type == "IEND") {
            ended = true;
        } else if (type == "sRGB") {
            srgb = true;
        } else if (type == "gAMA") {
            if (size != 4) return std::nullopt;
            gamma = double(u32(data)) / 100000.0;
        } else if (type == "tEXt") {
            const std::string_view text(reinterpret_cast<const char*>(data), size);
            const size_t zero = text.find('\0');
            if (zero == std::string_view::npos) return std::nullopt;
            if (text.substr(0, 5) == "meso:")
                loaded.info.metadata[std::string(text.substr(5, zero - 5))] =
                    std::string(text.substr(zero + 1));
        } else if (type == "iTXt" || type == "zTXt") {
            // meso's keys in compressed or tagged text: libpng reads them.
            if (std::string_view(reinterpret_cast<const char*>(data), std::min<size_t>(size, 5)) ==
                "meso:")
                return std::nullopt;
        } else if (type == "tRNS" || type == "PLTE" || !(type[0] & 0x20)) {
            return std::nullopt; // transparency, palettes and unknown critical chunks
        }
        // Other ancillary chunks (pHYs, iCCP, cHRM, tIME, ...) change no sample.
    }
    if (!ihdr || idats.empty()) return std::nullopt;
    const std::optional<PngHeader> header = parsePngHeader(ihdr);
    if (!header) return std::nullopt;
    const uint32_t width = header->width, height = header->height;
    const int bits = header->bits, channels = header->channels;
    const size_t bpp = header->bytesPerPixel, rowBytes = header->rowBytes, lineBytes = rowBytes + 1;

    // Pages zeroed by their first toucher, not here: a serial fill would delay the inflate.
    std::vector<unsigned char, ZeroedPageAllocator<unsigned char>> filtered(lineBytes * height);
    bool inflated = false;
    std::thread inflating([&] { inflated = inflateStream(idats, filtered); });
    // Meanwhile, on this thread: the inflate's pages faulted in ahead of it (zeroing a fresh
    // page costs the thread that touches it first, and this one is idle), the IDATs' CRCs (a
    // damaged chunk is declined, and libpng then names the damage) and the output's pages.
    prefaultPages(filtered.data(), filtered.size());
    bool ok = true;
    for (const std::span<const unsigned char>& idat : idats)
        ok = ok &&
             crcMatches(idat.data() - 4, uint32_t(idat.size()), u32(idat.data() + idat.size()));
    codes8 = codes8 && bits == 8;
    if (codes8)
        loaded.codes8 = CodeImage8(int(width), int(height), channels);
    else
        loaded.image = Image(int(width), int(height), channels);
    const std::span<unsigned char> outBytes =
        codes8 ? std::span<unsigned char>(loaded.codes8.data(), size_t(width) * height * channels)
               : std::span<unsigned char>(reinterpret_cast<unsigned char*>(loaded.image.data()),
                                          loaded.image.values().size() * sizeof(float));
    prefaultPages(outBytes.data(), outBytes.size());
    inflating.join();
    if (!ok || !inflated) return std::nullopt;
    // Rows are unfiltered against the row above, but a row filtered with None or Sub needs no row
    // above: each such row starts a run that unfilters apart from the others, on every core
    // (encoders that choose filters row by row write a few dozen such rows in a 2048-row map).
    // Each row's samples go out while it is in cache.
    std::vector<size_t> runStarts;
    for (size_t y = 0; y < height; ++y)
        if (y == 0 || filtered[y * lineBytes] <= 1) runStarts.push_back(y);
    runStarts.push_back(height);
    std::atomic<bool> damaged = false;
    parallelFor(runStarts.size() - 1, 1, [&](size_t firstRun, size_t lastRun) {
        for (size_t y = runStarts[firstRun]; y < runStarts[lastRun] && !damaged; ++y) {
            unsigned char* line = filtered.data() + y * lineBytes;
            if (!unfilterPngLine(line, y == 0 ? nullptr : line - lineBytes + 1, rowBytes, bpp)) {
                damaged = true;
                return;
            }
            storePngRow(line + 1, y, bits, codes8, loaded);
        }
    });
    if (damaged) return std::nullopt;
    loaded.info.format = "png";
    loaded.info.bitsPerChannel = bits;
    loaded.info.isFloat = false;
    loaded.info.colorSpaceTag = pngColorTag(srgb, gamma);
    return loaded;
}

} // namespace meso
