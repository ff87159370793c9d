#include <meso/core/atomic_file.h>

#include <atomic>
#include <fstream>
#include <system_error>
#include <unistd.h>

namespace meso {

namespace fs = std::filesystem;

namespace {
std::atomic<unsigned> gTemporaryCounter{0};
}

AtomicFile::AtomicFile(fs::path target) : mTarget(std::move(target)) {
    const fs::path dir = mTarget.has_parent_path() ? mTarget.parent_path() : fs::path(".");
    // Built with append: GCC 12 warns falsely (-Wrestrict) on a chain of operator+.
    std::string name(".");
    name.append(mTarget.stem().string());
    name.append(".meso-tmp-");
    name.append(std::to_string(getpid()));
    name.append("-");
    name.append(std::to_string(gTemporaryCounter.fetch_add(1)));
    name.append(mTarget.extension().string());
    mTemporary = dir / name;
}

AtomicFile::~AtomicFile() {
    if (!mCommitted) {
        std::error_code ignored;
        fs::remove(mTemporary, ignored);
    }
}

Status AtomicFile::commit() {
    std::error_code error;
    fs::rename(mTemporary, mTarget, error);
    if (error) return outputError(mTarget.string(), "cannot rename into place: " + error.message());
    mCommitted = true;
    return {};
}

const AtomicFile& AtomicFileSet::stage(fs::path target) {
    mFiles.push_back(std::make_unique<AtomicFile>(std::move(target)));
    return *mFiles.back();
}

fs::path AtomicFileSet::stagedPath(const fs::path& target) const {
    for (const auto& file : mFiles)
        if (file->target() == target) return file->temporaryPath();
    return {};
}

Status AtomicFileSet::commit() {
    for (const auto& file : mFiles) {
        std::error_code error;
        if (fs::is_directory(file->target(), error))
            return outputError(file->target().string(), "is a directory");
    }
    for (const auto& file : mFiles) MESO_TRY(file->commit());
    return {};
}

Status writeFileAtomically(const fs::path& target, std::span<const char> bytes) {
    AtomicFile file(target);
    {
        std::ofstream out(file.temporaryPath(), std::ios::binary);
        if (!out) return outputError(target.string(), "cannot create file");
        out.write(bytes.data(), std::streamsize(bytes.size()));
        out.flush();
        if (!out) return outputError(target.string(), "cannot write file");
    }
    return file.commit();
}

Status checkOutputs(std::span<const std::string> outputs, std::span<const std::string> inputs) {
    for (const std::string& output : outputs) {
        const fs::path path(output);
        const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
        std::error_code error;
        if (!fs::is_directory(dir, error))
            return outputError(output, "output directory does not exist");
        for (const std::string& input : inputs) {
            if (fs::exists(path, error) && fs::equivalent(path, fs::path(input), error))
                return outputError(output, "refusing to overwrite an input file");
            if (fs::weakly_canonical(path, error) == fs::weakly_canonical(fs::path(input), error))
                return outputError(output, "refusing to overwrite an input file");
        }
    }
    return {};
}

} // namespace meso
