// Atomic output: a file is written under a temporary name beside its target and renamed over
// the target only once it is complete, so a failed or interrupted command never leaves a
// half-written file, and an existing target stays intact until the new one is whole.
#pragma once

#include <meso/core/result.h>

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace meso {

class AtomicFile {
public:
    // The temporary name keeps the target's extension, so that writers that choose a format
    // by extension (OpenImageIO) write the right one.
    explicit AtomicFile(std::filesystem::path target);
    ~AtomicFile(); // removes the temporary file unless commit() succeeded
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    const std::filesystem::path& temporaryPath() const { return mTemporary; }
    const std::filesystem::path& target() const { return mTarget; }

    // Renames the temporary file to the target.
    Status commit();

private:
    std::filesystem::path mTarget;
    std::filesystem::path mTemporary;
    bool mCommitted = false;
};

// Several outputs of one command, all or none: each is written under its temporary name, and
// commit() renames them into place only once every one is written, after checking that no
// target is a folder. Whatever is not committed is removed.
class AtomicFileSet {
public:
    // A new output; write to its temporaryPath().
    const AtomicFile& stage(std::filesystem::path target);
    // Where `target` waits until commit() (empty: not staged).
    std::filesystem::path stagedPath(const std::filesystem::path& target) const;
    Status commit();

private:
    std::vector<std::unique_ptr<AtomicFile>> mFiles; // unique_ptr: an AtomicFile never moves
};

// Writes bytes to `target` atomically.
Status writeFileAtomically(const std::filesystem::path& target, std::span<const char> bytes);

// An output error if any output names the same file as any input (so a command never
// overwrites one of its own inputs), or if an output's directory does not exist.
Status checkOutputs(std::span<const std::string> outputs, std::span<const std::string> inputs);

} // namespace meso
