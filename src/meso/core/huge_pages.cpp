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

namespace {
// Below this a block comes from calloc: mmap per block would cost more than it saves.
constexpr size_t kMappedBytes = size_t(1) << 20;
} // namespace

void* allocateZeroedPages(size_t bytes) {
    if (bytes == 0) bytes = 1;
    if (bytes < kMappedBytes) {
        if (void* p = std::calloc(1, bytes)) return p;
        throw std::bad_alloc();
    }
    void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    adviseHugePages(p, bytes);
    return p;
}

void freeZeroedPages(void* data, size_t bytes) {
    if (!data) return;
    if (bytes == 0) bytes = 1;
    if (bytes < kMappedBytes)
        std::free(data);
    else
        munmap(data, bytes);
}

} // namespace meso
