// End-to-end tests of `meso bench normal-filtering`: a tiny configuration runs, its numbers are
// sane (the filtered representation beats conventional mip-mapping where many texels fall in a
// pixel), and --docs rewrites the section and writes the strips.
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace meso::test {

namespace {

std::vector<std::string> words(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

std::string readAll(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Makes DIR/docs/PERFORMANCE.md with the section the suite writes into, and DIR/docs/images.
void makeDocsTree(const ScratchDir& dir) {
    std::filesystem::create_directories(dir / "docs/images");
    std::ofstream(dir / "docs/PERFORMANCE.md")
        << "# Performance\n\n## Normal-map filtering\n\nprose stays\n\n## Renderer\n\nkept\n";
}

} // namespace

TEST(BenchNormalFiltering, QuickRunBeatsMipMappingAtTheFarthestDistanceAndWritesDocs) {
    ScratchDir dir("bench-normal-filtering");
    makeDocsTree(dir);
    const CommandResult r =
        runMeso("bench normal-filtering --quick --quiet --docs '" + dir.path().string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // The farthest plane bucket: scene texels pixels box toksvig lean vmf texture-space ...
    std::vector<std::string> farthest;
    std::istringstream out(r.out);
    for (std::string line; std::getline(out, line) && line.rfind("ms per frame", 0) != 0;)
        if (line.rfind("plane ", 0) == 0) farthest = words(line);
    ASSERT_GE(farthest.size(), 8u) << r.out;
    const double box = std::stod(farthest[3]), toksvig = std::stod(farthest[4]);
    const double vmf = std::stod(farthest[6]), textureSpace = std::stod(farthest[7]);
    EXPECT_GT(std::stoi(farthest[2]), 0);
    EXPECT_GT(box, 0.0);
    EXPECT_LT(vmf, box);
    EXPECT_LT(vmf, toksvig);
    EXPECT_LT(textureSpace, box);

    const std::string doc = readAll(dir / "docs/PERFORMANCE.md");
    EXPECT_NE(doc.find("prose stays"), std::string::npos);
    EXPECT_NE(doc.find("## Renderer\n\nkept"), std::string::npos);
    EXPECT_NE(doc.find("| plane | 16-64 |"), std::string::npos) << doc;
    EXPECT_NE(doc.find("meso bench normal-filtering --quick"), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(dir / "docs/images/normal_filtering_gpu_plane.png"));

    // A second run replaces the generated block instead of adding another.
    ASSERT_EQ(runMeso("bench normal-filtering --quick --quiet --docs '" + dir.path().string() + "'")
                  .exitCode,
              0);
    const std::string again = readAll(dir / "docs/PERFORMANCE.md");
    EXPECT_EQ(again.find("| plane | 16-64 |"), again.rfind("| plane | 16-64 |"));
}

TEST(BenchNormalFiltering, DocsRootWithoutPerformanceMdIsAnInputError) {
    ScratchDir dir("bench-normal-filtering-nodocs");
    const CommandResult r =
        runMeso("bench normal-filtering --quick --quiet --docs '" + dir.path().string() + "'");
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("PERFORMANCE.md'"), std::string::npos) << r.err;
}

} // namespace meso::test
