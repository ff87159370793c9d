#include <meso/core/markdown_section.h>

#include <gtest/gtest.h>

namespace meso {
namespace {

const std::string kDoc = "# Performance\n\n## A\n\nold a\n\n## A (more)\n\nkeep\n\n## B\n\nb\n";

TEST(MarkdownSection, ReplacesOnlyTheNamedSection) {
    EXPECT_EQ(replaceMarkdownSection(kDoc, "## A", "## A\n\nnew a\n"),
              "# Performance\n\n## A\n\nnew a\n\n## A (more)\n\nkeep\n\n## B\n\nb\n");
}

TEST(MarkdownSection, HeadingMatchesWholeLinesOnly) {
    EXPECT_EQ(replaceMarkdownSection(kDoc, "## A (more)", "## A (more)\n\nnew\n"),
              "# Performance\n\n## A\n\nold a\n\n## A (more)\n\nnew\n\n## B\n\nb\n");
}

TEST(MarkdownSection, LastSectionRunsToTheEnd) {
    EXPECT_EQ(replaceMarkdownSection(kDoc, "## B", "## B\n\nc\n"),
              "# Performance\n\n## A\n\nold a\n\n## A (more)\n\nkeep\n\n## B\n\nc\n");
}

TEST(MarkdownSection, MissingSectionIsAppended) {
    EXPECT_EQ(replaceMarkdownSection("# P\n", "## C", "## C\n\nc\n"), "# P\n\n## C\n\nc\n");
    EXPECT_EQ(replaceMarkdownSection("", "## C", "## C\n"), "## C\n");
}

} // namespace
} // namespace meso
