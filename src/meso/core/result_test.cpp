#include <meso/core/result.h>

#include <gtest/gtest.h>

namespace meso {

namespace {
Result<int> half(int v) {
    if (v % 2) return inputError("numbers.txt", "odd value", "line 3");
    return v / 2;
}
Status quarter(int v, int& out) {
    Result<int> h = half(v);
    MESO_TRY(h);
    out = *h / 2;
    return {};
}
} // namespace

TEST(Result, CarriesValueOrError) {
    EXPECT_EQ(*half(8), 4);
    const Result<int> bad = half(3);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().message(), "odd value 'numbers.txt' (line 3)");
    EXPECT_EQ(bad.error().kind, ErrorKind::kInput);
}

TEST(Result, TryPropagatesTheError) {
    int out = 0;
    EXPECT_TRUE(quarter(8, out).ok());
    EXPECT_EQ(out, 2);
    const Status failed = quarter(5, out);
    ASSERT_FALSE(failed.ok());
    EXPECT_EQ(failed.error().place, "line 3");
}

} // namespace meso
