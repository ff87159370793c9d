// Transparent huge pages for big work arrays. On virtual machines a first touch of a 4 KiB
// page can cost tens of microseconds, so filling a fresh 100 MB array costs more than the
// algorithm that uses it; 2 MiB pages make that fifty times cheaper. The kernel decides
// (THP "madvise" mode): where it refuses, nothing changes but speed.
#pragma once

#include <cstddef>
#include <vector>

namespace meso {

// Asks for huge pages on the whole 2 MiB-aligned part of [data, data + bytes). Harmless on any
// memory; only worth it before the memory is first touched. No-op for ranges under 4 MiB.
void adviseHugePages(void* data, size_t bytes);

// Reserves room for `count` elements and advises huge pages on it, before anything is written,
// so a following resize/assign/push_back fills huge pages. The vector must be empty.
template <class T>
void reserveHugePages(std::vector<T>& v, size_t count) {
    v.reserve(count);
    adviseHugePages(v.data(), count * sizeof(T));
}

// reserveHugePages, then assign(count, value).
template <class T>
void assignHugePages(std::vector<T>& v, size_t count, const T& value) {
    v.clear();
    v.shrink_to_fit();
    reserveHugePages(v, count);
    v.assign(count, value);
}

} // namespace meso
