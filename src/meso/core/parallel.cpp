#include <meso/core/parallel.h>

#include <meso/core/check.h>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

namespace meso {

size_t chunkCount(size_t count, size_t grain) {
    MESO_CHECK(grain > 0, "grain must be positive");
    return (count + grain - 1) / grain;
}

void parallelFor(size_t count, size_t grain, const std::function<void(size_t, size_t)>& body) {
    const size_t chunks = chunkCount(count, grain);
    if (chunks == 0) return;
    if (chunks == 1) {
        body(0, count);
        return;
    }
    // One task per chunk with a simple partitioner: the chunk boundaries never depend on how
    // many threads steal work.
    tbb::parallel_for(
        tbb::blocked_range<size_t>(0, chunks, 1),
        [&](const tbb::blocked_range<size_t>& r) {
            for (size_t c = r.begin(); c != r.end(); ++c) {
                const size_t begin = c * grain;
                const size_t end = begin + grain < count ? begin + grain : count;
                body(begin, end);
            }
        },
        tbb::simple_partitioner());
}

struct ThreadLimit::Impl {
    std::unique_ptr<tbb::global_control> control;
};

ThreadLimit::ThreadLimit(int threads) : mImpl(std::make_unique<Impl>()) {
    if (threads > 0)
        mImpl->control = std::make_unique<tbb::global_control>(
            tbb::global_control::max_allowed_parallelism, size_t(threads));
}

ThreadLimit::~ThreadLimit() = default;

int activeThreadCount() {
    return int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
}

} // namespace meso
