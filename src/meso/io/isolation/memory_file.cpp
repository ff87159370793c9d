#include <meso/io/isolation/memory_file.h>

#include <cerrno>
#include <cstring>
#include <sys/mman.h>
#include <unistd.h>
#include <utility>

namespace meso {

MemoryFile::MemoryFile(int fd) : mFd(fd), mPath("/proc/self/fd/" + std::to_string(fd)) {}

MemoryFile::MemoryFile(MemoryFile&& other) noexcept
    : mFd(std::exchange(other.mFd, -1)), mPath(std::move(other.mPath)) {}

MemoryFile::~MemoryFile() {
    if (mFd >= 0) ::close(mFd);
}

Result<MemoryFile> MemoryFile::holding(std::span<const char> bytes, const std::string& name) {
    const auto failed = [&name] {
        return inputError(name,
                          "cannot hold the file in memory: " + std::string(std::strerror(errno)));
    };
    const int fd = ::memfd_create("meso-file", MFD_CLOEXEC);
    if (fd < 0) return failed();
    MemoryFile file(fd);
    for (size_t written = 0; written < bytes.size();) {
        const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return failed();
        written += size_t(n);
    }
    return file;
}

Error MemoryFile::named(Error error, const std::string& name) const {
    for (std::string* text : {&error.file, &error.problem, &error.place})
        for (size_t at = 0; (at = text->find(mPath, at)) != std::string::npos; at += name.size())
            text->replace(at, mPath.size(), name);
    return error;
}

} // namespace meso
