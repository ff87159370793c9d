// Little-endian fields of binary file formats (DDS, KTX2): appended to a byte vector, or read
// from a span at an offset the caller has checked against the span's size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace meso {

inline void putU32(std::vector<uint8_t>& out, uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
}
inline void putU64(std::vector<uint8_t>& out, uint64_t v) {
    for (int i = 0; i < 8; ++i) out.push_back(uint8_t(v >> (8 * i)));
}
inline void setU32(std::vector<uint8_t>& out, size_t offset, uint32_t v) {
    for (int i = 0; i < 4; ++i) out[offset + size_t(i)] = uint8_t(v >> (8 * i));
}
inline void setU64(std::vector<uint8_t>& out, size_t offset, uint64_t v) {
    for (int i = 0; i < 8; ++i) out[offset + size_t(i)] = uint8_t(v >> (8 * i));
}
inline uint32_t getU32(std::span<const uint8_t> in, size_t offset) {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= uint32_t(in[offset + size_t(i)]) << (8 * i);
    return v;
}
inline uint64_t getU64(std::span<const uint8_t> in, size_t offset) {
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= uint64_t(in[offset + size_t(i)]) << (8 * i);
    return v;
}
// Zero bytes up to the next multiple of `alignment`.
inline void padTo(std::vector<uint8_t>& out, size_t alignment) {
    while (out.size() % alignment) out.push_back(0);
}

} // namespace meso
