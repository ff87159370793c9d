// Transparent huge pages for big work arrays. On virtual machines a first touch of a 4 KiB
// page can cost tens of microseconds, so filling a fresh 100 MB array costs more than the
// algorithm that uses it; 2 MiB pages make that fifty times cheaper. The kernel decides
// (THP "madvise" mode): where it refuses, nothing changes but speed.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace meso {

// Asks for huge pages on the whole 2 MiB-aligned part of [data, data + bytes). Harmless on any
// memory; only worth it before the memory is first touched. No-op for ranges under 4 MiB.
void adviseHugePages(void* data, size_t bytes);

// Faults in the whole pages of [data, data + bytes) as writable without changing a byte, so
// another thread may be writing them meanwhile (MADV_POPULATE_WRITE); a no-op where the kernel
// lacks it. For a thread that is idle while another fills a fresh buffer: a first touch's page
// zeroing then costs the idle thread.
void prefaultPages(void* data, size_t bytes);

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

// Memory that starts as zero without being written: big blocks come straight from the kernel
// (fresh anonymous pages, huge where it agrees), small ones from calloc. Value-initializing
// construction is therefore a no-op, so std::vector<T, ZeroedPageAllocator<T>>(n) costs no
// serial fill: each page is zeroed by its first toucher, which in a parallel pass is the thread
// that fills it. Only for trivial T whose zero bytes mean zero (float, integers), and only for
// vectors sized once: shrinking then growing again would keep the old values.
void* allocateZeroedPages(size_t bytes);
void freeZeroedPages(void* data, size_t bytes);

template <class T>
struct ZeroedPageAllocator {
    using value_type = T;
    ZeroedPageAllocator() = default;
    template <class U>
    ZeroedPageAllocator(const ZeroedPageAllocator<U>&) {}
    T* allocate(size_t n) {
        if (n > size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
        return static_cast<T*>(allocateZeroedPages(n * sizeof(T)));
    }
    void deallocate(T* p, size_t n) { freeZeroedPages(p, n * sizeof(T)); }
    template <class U>
    void construct(U*) noexcept {} // already zero
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(static_cast<Args&&>(args)...);
    }
    template <class U>
    bool operator==(const ZeroedPageAllocator<U>&) const {
        return true;
    }
};

} // namespace meso
