#include <meso/core/parallel.h>

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <vector>

namespace meso {

namespace {

// A float sum that depends on the order of additions: reduced per chunk, combined in order.
float chunkedSum(size_t count, size_t grain) {
    std::vector<float> partial(chunkCount(count, grain), 0.0f);
    parallelFor(count, grain, [&](size_t begin, size_t end) {
        float sum = 0;
        for (size_t i = begin; i < end; ++i) sum += std::sin(float(i)) * 1e-3f + 1e-7f * float(i);
        partial[begin / grain] = sum;
    });
    float total = 0;
    for (float p : partial) total += p;
    return total;
}

} // namespace

TEST(ParallelFor, CoversEveryIndexOnce) {
    std::vector<std::atomic<int>> hits(10007);
    parallelFor(hits.size(), 64, [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) hits[i]++;
    });
    for (const auto& h : hits) ASSERT_EQ(h.load(), 1);
}

TEST(ParallelFor, ChunksAreFixedWhateverTheThreadCount) {
    float one = 0, two = 0, all = 0;
    {
        ThreadLimit limit(1);
        EXPECT_EQ(activeThreadCount(), 1);
        one = chunkedSum(100003, 1000);
    }
    {
        ThreadLimit limit(2);
        two = chunkedSum(100003, 1000);
    }
    all = chunkedSum(100003, 1000);
    EXPECT_EQ(one, two); // bit-identical, not merely close
    EXPECT_EQ(one, all);
}

TEST(ParallelFor, EmptyRangeCallsNothing) {
    bool called = false;
    parallelFor(0, 16, [&](size_t, size_t) { called = true; });
    EXPECT_FALSE(called);
    EXPECT_EQ(chunkCount(0, 16), 0u);
    EXPECT_EQ(chunkCount(17, 16), 2u);
}

} // namespace meso
