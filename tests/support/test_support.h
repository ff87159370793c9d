// Helpers for end-to-end tests: run the `meso` command, make scratch folders, read outputs.
#pragma once

#include <filesystem>
#include <string>

namespace meso::test {

struct CommandResult {
    int exitCode = -1;
    std::string out; // stdout
    std::string err; // stderr
};

// Runs `meso <arguments>` (the binary named by $MESO_EXE) through the shell.
CommandResult runMeso(const std::string& arguments);

// A fresh empty folder under the build tree, removed when the object dies.
class ScratchDir {
public:
    explicit ScratchDir(const std::string& name);
    ~ScratchDir();
    const std::filesystem::path& path() const { return mPath; }
    std::string operator/(const std::string& file) const { return (mPath / file).string(); }

private:
    std::filesystem::path mPath;
};

// $MESO_SOURCE_DIR/<relative>.
std::string sourcePath(const std::string& relative);

// Writes `text` to `path`, replacing the file.
void writeFile(const std::string& path, const std::string& text);

// The whole file as bytes (empty if it cannot be read).
std::string readBytes(const std::string& path);

// Files in `dir` (names only, sorted), so tests can assert that nothing was written.
std::string listFiles(const std::filesystem::path& dir);

} // namespace meso::test
