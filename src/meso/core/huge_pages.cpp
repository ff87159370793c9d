#include <meso/core/huge_pages.h>

#include <cstdint>
#include <cstdlib>
#include <new>
#include <sys/mman.h>

namespace meso {

void adviseHugePages(void* data, size_t bytes) {
    constexpr uintptr_t kHuge = uintptr_t(2) << 20;
    if (!data || bytes < 2 * kHuge) return;
    const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
    const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(kHuge - 1);
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

void prefaultPages(void* data, size_t bytes) {
#ifdef MADV_POPULATE_WRITE
    constexpr uintptr_t kPage = 4096;
    const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + kPage - 1) & ~(kPage - 1);
    const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(kPage - 1);
    if (data && end > begin)
        madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
#else
    (void)data, (void)bytes;
#endif
}

namespace {
// Below this a block comes from calloc: mmap per block would cost more than it saves.
constexpr size_t kMappedBytes = size_t(1) << 20;
} // namespace

namespace {
constexpr size_t kHugeBytes = size_t(2) << 20;

// Mapped blocks from 4 MiB on are whole huge pages: a start on a 2 MiB boundary and a length
// rounded up to one (untouched pages cost nothing), so no 4 KiB pages are left at the ends,
// where they would cost up to a thousand first-touch faults each.
size_t mappedLength(size_t bytes) {
    return bytes < 2 * kHugeBytes ? bytes : (bytes + kHugeBytes - 1) & ~(kHugeBytes - 1);
}
} // namespace

void* allocateZeroedPages(size_t bytes) {
    if (bytes == 0) bytes = 1;
    if (bytes < kMappedBytes) {
        if (void* p = std::calloc(1, bytes)) return p;
        throw std::bad_alloc();
    }
    const size_t length = mappedLength(bytes);
    if (bytes < 2 * kHugeBytes) {
        void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (p == MAP_FAILED) throw std::bad_alloc();
        return p;
    }
    // A huge page more than needed, then the unaligned head and the tail given back.
    void* p = mmap(nullptr, length + kHugeBytes, PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    const uintptr_t raw = reinterpret_cast<uintptr_t>(p);
    const uintptr_t aligned = (raw + kHugeBytes - 1) & ~uintptr_t(kHugeBytes - 1);
    if (aligned > raw) munmap(p, aligned - raw);
    const uintptr_t end = aligned + length, rawEnd = raw + length + kHugeBytes;
    if (rawEnd > end) munmap(reinterpret_cast<void*>(end), rawEnd - end);
    adviseHugePages(reinterpret_cast<void*>(aligned), length);
    return reinterpret_cast<void*>(aligned);
}

void freeZeroedPages(void* data, size_t bytes) {
    if (!data) return;
    if (bytes == 0) bytes = 1;
    if (bytes < kMappedBytes)
        std::free(data);
    else
        munmap(data, mappedLength(bytes));
}

} // namespace meso
