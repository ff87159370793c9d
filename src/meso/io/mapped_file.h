// A whole file mapped read-only into memory: the mesh readers parse it in place, on all cores,
// without a copy. Opening checks what a user gets wrong first (missing file, a directory, no
// read permission) and names it in the Error.
#pragma once

#include <meso/core/result.h>

#include <cstddef>
#include <span>
#include <string>

namespace meso {

// Succeeds if `path` names a regular file meso may read; the Error says why not otherwise.
Status checkReadableFile(const std::string& path);

class MappedFile {
public:
    static Result<MappedFile> open(const std::string& path);

    MappedFile() = default;
    MappedFile(MappedFile&& other) noexcept;
    MappedFile& operator=(MappedFile&& other) noexcept;
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    ~MappedFile();

    // The file's bytes; empty for an empty file.
    std::span<const char> bytes() const { return {mData, mSize}; }

private:
    const char* mData = nullptr;
    size_t mSize = 0;
};

} // namespace meso
