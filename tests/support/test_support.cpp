#include "support/test_support.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace meso::test {

namespace {

std::string env(const char* name, const char* fallback) {
    const char* value = std::getenv(name);
    return value ? value : fallback;
}

std::string slurp(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

CommandResult runMeso(const std::string& arguments) {
    static int counter = 0;
    const std::filesystem::path base =
        std::filesystem::temp_directory_path() /
        ("meso-cmd-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
    const std::string outPath = base.string() + ".out", errPath = base.string() + ".err";
    // Built with append rather than a chain of operator+: GCC 12 misreports the chain as
    // -Wrestrict at -O3.
    std::string command = "'";
    command.append(env("MESO_EXE", "meso")).append("' ").append(arguments);
    command.append(" >'").append(outPath).append("' 2>'").append(errPath).append("' </dev/null");
    const int status = std::system(command.c_str());
    CommandResult result;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    result.out = slurp(outPath);
    result.err = slurp(errPath);
    std::filesystem::remove(outPath);
    std::filesystem::remove(errPath);
    return result;
}

ScratchDir::ScratchDir(const std::string& name) {
    mPath = std::filesystem::path(env("MESO_BINARY_DIR", ".")) / "test-scratch" /
            (name + "-" + std::to_string(getpid()));
    std::filesystem::remove_all(mPath);
    std::filesystem::create_directories(mPath);
}

ScratchDir::~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(mPath, ignored);
}

std::string sourcePath(const std::string& relative) {
    return (std::filesystem::path(env("MESO_SOURCE_DIR", ".")) / relative).string();
}

void writeFile(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string listFiles(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    std::string joined;
    for (const std::string& n : names) {
        // (Not `(empty ? "" : " ") + n`: GCC 12 misreports that as -Wrestrict at -O3.)
        if (!joined.empty()) joined += ' ';
        joined += n;
    }
    return joined;
}

} // namespace meso::test
