#include <meso/core/text.h>

#include <gtest/gtest.h>

namespace meso {

TEST(Text, LowerExtension) {
    EXPECT_EQ(lowerExtension("dir.v2/Normal.PNG"), ".png");
    EXPECT_EQ(lowerExtension("noext"), "");
}

TEST(Text, EditDistance) {
    EXPECT_EQ(editDistance("sobel", "sobel"), 0u);
    EXPECT_EQ(editDistance("mikktspase", "mikktspace"), 1u);
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
    EXPECT_EQ(editDistance("", "abc"), 3u);
}

} // namespace meso
