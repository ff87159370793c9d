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
