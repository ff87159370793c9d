#include <meso/core/atomic_file.h>

#include "support/test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace meso {

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

size_t fileCount(const fs::path& dir) {
    return size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

} // namespace

TEST(AtomicFile, WritesThenRenames) {
    const test::ScratchDir scratchDir("atomic-write");
    const fs::path& dir = scratchDir.path();
    const std::string text = "hello";
    ASSERT_TRUE(writeFileAtomically(dir / "a.txt", std::span<const char>(text)).ok());
    EXPECT_EQ(slurp(dir / "a.txt"), "hello");
    EXPECT_EQ(fileCount(dir), 1u); // no temporary left behind
}

TEST(AtomicFile, UncommittedLeavesTargetUntouched) {
    const test::ScratchDir scratchDir("atomic-abandon");
    const fs::path& dir = scratchDir.path();
    {
        std::ofstream(dir / "keep.png") << "old";
        AtomicFile file(dir / "keep.png");
        EXPECT_EQ(file.temporaryPath().extension(), ".png"); // writers pick formats by extension
        std::ofstream(file.temporaryPath()) << "half-written";
    } // destroyed without commit
    EXPECT_EQ(slurp(dir / "keep.png"), "old");
    EXPECT_EQ(fileCount(dir), 1u);
}

// A set commits all its files or none: a target that is a folder stops the commit before any
// file is renamed, and the staged files are removed with the set.
TEST(AtomicFileSet, CommitsAllOrNone) {
    const test::ScratchDir scratchDir("atomic-set");
    const fs::path& dir = scratchDir.path();
    {
        AtomicFileSet set;
        std::ofstream(set.stage(dir / "a.png").temporaryPath()) << "a";
        std::ofstream(set.stage(dir / "b.png").temporaryPath()) << "b";
        EXPECT_EQ(set.stagedPath(dir / "b.png").extension(), ".png");
        EXPECT_TRUE(set.stagedPath(dir / "c.png").empty());
        ASSERT_TRUE(set.commit().ok());
    }
    EXPECT_EQ(slurp(dir / "a.png"), "a");
    EXPECT_EQ(slurp(dir / "b.png"), "b");
    fs::create_directory(dir / "folder.png");
    {
        AtomicFileSet set;
        std::ofstream(set.stage(dir / "a.png").temporaryPath()) << "new a";
        std::ofstream(set.stage(dir / "folder.png").temporaryPath()) << "x";
        const Status s = set.commit();
        ASSERT_FALSE(s.ok());
        EXPECT_EQ(s.error().file, (dir / "folder.png").string());
    }
    EXPECT_EQ(slurp(dir / "a.png"), "a"); // not renamed: the folder was found first
    EXPECT_EQ(fileCount(dir), 3u);        // a.png, b.png, folder.png: no temporary left
}

TEST(AtomicFile, RefusesToOverwriteAnInput) {
    const test::ScratchDir scratchDir("atomic-inputs");
    const fs::path& dir = scratchDir.path();
    std::ofstream(dir / "in.png") << "x";
    const std::string in = (dir / "in.png").string();
    const std::string sameViaDot = (dir / "." / "in.png").string();
    const std::vector<std::string> inputs = {in};
    const std::vector<std::string> outputs = {sameViaDot};
    const Status status = checkOutputs(outputs, inputs);
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().kind, ErrorKind::kOutput);
    EXPECT_NE(status.error().problem.find("overwrite an input"), std::string::npos);
}

TEST(AtomicFile, RefusesAMissingOutputDirectory) {
    const std::vector<std::string> outputs = {"/nonexistent-meso-dir/out.png"};
    const Status status = checkOutputs(outputs, {});
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().message(),
              "output directory does not exist '/nonexistent-meso-dir/out.png'");
}

} // namespace meso
