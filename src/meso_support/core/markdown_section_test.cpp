#include <meso_support/core/markdown_section.h>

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

const std::string kMarked = "## A\n\nprose\n<!-- b -->\nold\n<!-- e -->\nmore prose\n\n## B\n\n"
                            "<!-- b -->\nnot this one\n<!-- e -->\n";

TEST(MarkedBlock, ReplacesTheBlockInsideItsSectionAndKeepsTheProse) {
    EXPECT_EQ(replaceMarkedBlock(kMarked, "## A", "<!-- b -->", "<!-- e -->",
                                 "<!-- b -->\nnew\n<!-- e -->"),
              "## A\n\nprose\n<!-- b -->\nnew\n<!-- e -->\nmore prose\n\n## B\n\n"
              "<!-- b -->\nnot this one\n<!-- e -->\n");
}

TEST(MarkedBlock, MissingBlockGoesAtTheSectionsEnd) {
    EXPECT_EQ(replaceMarkedBlock("## A\n\nprose\n\n## B\n\nb\n", "## A", "<!-- b -->", "<!-- e -->",
                                 "<!-- b -->\nx\n<!-- e -->"),
              "## A\n\nprose\n\n<!-- b -->\nx\n<!-- e -->\n\n## B\n\nb\n");
    EXPECT_EQ(replaceMarkedBlock("## A\n\nprose\n", "## A", "<!-- b -->", "<!-- e -->",
                                 "<!-- b -->\nx\n<!-- e -->"),
              "## A\n\nprose\n\n<!-- b -->\nx\n<!-- e -->\n");
    // A block in the next section is not this section's.
    EXPECT_EQ(replaceMarkedBlock("## A\n\np\n\n## B\n<!-- b -->\ny\n<!-- e -->\n", "## A",
                                 "<!-- b -->", "<!-- e -->", "<!-- b -->\nx\n<!-- e -->"),
              "## A\n\np\n\n<!-- b -->\nx\n<!-- e -->\n\n## B\n<!-- b -->\ny\n<!-- e -->\n");
}

TEST(MarkedBlock, MissingSectionIsAppendedWithItsHeading) {
    EXPECT_EQ(replaceMarkedBlock("# P\n", "## C", "<b>", "<e>", "<b>\nx\n<e>"),
              "# P\n\n## C\n\n<b>\nx\n<e>\n");
}

} // namespace
} // namespace meso
