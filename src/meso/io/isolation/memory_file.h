// Bytes held in memory as a file (memfd): readers that take a path open it by its /proc/self/fd
// path, and meso's reader process receives a copy of its descriptor. Nothing touches the disk.
#pragma once

#include <meso/core/result.h>

#include <span>
#include <string>

namespace meso {

class MemoryFile {
public:
    // A memory file holding `bytes`; errors name `name`.
    static Result<MemoryFile> holding(std::span<const char> bytes, const std::string& name);
    MemoryFile(MemoryFile&& other) noexcept;
    MemoryFile& operator=(MemoryFile&&) = delete;
    MemoryFile(const MemoryFile&) = delete;
    ~MemoryFile();

    int descriptor() const { return mFd; }
    // "/proc/self/fd/N": opens the same bytes in this process.
    const std::string& path() const { return mPath; }
    // The error with path() replaced by `name`, wherever it names the file.
    Error named(Error error, const std::string& name) const;

private:
    explicit MemoryFile(int fd);
    int mFd = -1;
    std::string mPath;
};

} // namespace meso
