// Parallel loops on oneTBB with deterministic partitioning: the range is cut into fixed chunks
// of `grain` items whatever the thread count, so work that reduces per chunk and then combines
// the chunks in index order gives the same bytes at any --threads.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>

namespace meso {

// Calls body(begin, end) over disjoint chunks [begin, end) covering [0, count). Chunks are
// grain items long (the last may be shorter); they may run in any order and concurrently.
void parallelFor(size_t count, size_t grain, const std::function<void(size_t, size_t)>& body);

// Number of chunks parallelFor(count, grain, ...) makes, and chunk i's range: lets callers
// keep one partial result per chunk and combine them in order.
size_t chunkCount(size_t count, size_t grain);

// Limits every parallel loop to `threads` worker threads while the object lives
// (0 = all hardware threads). The CLI holds one for --threads.
class ThreadLimit {
public:
    explicit ThreadLimit(int threads);
    ~ThreadLimit();
    ThreadLimit(const ThreadLimit&) = delete;
    ThreadLimit& operator=(const ThreadLimit&) = delete;

private:
    struct Impl;
    std::unique_ptr<Impl> mImpl;
};

// Threads parallel loops may use now.
int activeThreadCount();

} // namespace meso
