// Building and taking apart PNG files byte by byte in tests: big-endian words, chunks with
// their CRC, and a pattern image whose rows exercise every filter.
#pragma once

#include <meso/core/image.h>

#include <zlib.h>

#include <cstdint>
#include <span>
#include <string>

namespace meso::test {

// Values that differ from texel to texel and row to row in ways every PNG filter sees, at
// multiples of 1/255 (exact in 8 and 16 bits).
inline Image pngPattern(int w, int h, int channels) {
    Image image(w, h, channels);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < channels; ++c)
                image.at(x, y, c) =
                    float((x * 5 + y * 3 + c * 41 + (x * y) % 17 + (x / 9) * (y / 7)) % 256) /
                    255.0f;
    return image;
}

inline uint32_t bigEndian32(const std::string& s, size_t at) {
    return uint32_t(uint8_t(s[at])) << 24 | uint32_t(uint8_t(s[at + 1])) << 16 |
           uint32_t(uint8_t(s[at + 2])) << 8 | uint32_t(uint8_t(s[at + 3]));
}

inline void appendBigEndian32(std::string& out, uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) out.push_back(char(v >> s));
}

// A chunk: length, type, data, CRC of type and data.
inline void appendPngChunk(std::string& out, const std::string& type, const std::string& data) {
    appendBigEndian32(out, uint32_t(data.size()));
    const std::string body = type + data;
    out += body;
    appendBigEndian32(
        out, uint32_t(crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()))));
}

inline std::span<const unsigned char> bytesOf(const std::string& s) {
    return {reinterpret_cast<const unsigned char*>(s.data()), s.size()};
}

} // namespace meso::test
