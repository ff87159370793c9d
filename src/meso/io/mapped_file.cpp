#include <meso/io/mapped_file.h>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <utility>

namespace meso {

Status checkReadableFile(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return inputError(path, "file not found");
    if (S_ISDIR(st.st_mode)) return inputError(path, "is a directory");
    if (!S_ISREG(st.st_mode)) return inputError(path, "is not a regular file");
    if (::access(path.c_str(), R_OK) != 0) return inputError(path, "cannot open file");
    return {};
}

Result<MappedFile> MappedFile::open(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        struct stat st {};
        if (::stat(path.c_str(), &st) != 0) return inputError(path, "file not found");
        return inputError(path, "cannot open file");
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        ::close(fd);
        return inputError(path, "cannot open file");
    }
    if (S_ISDIR(st.st_mode)) {
        ::close(fd);
        return inputError(path, "is a directory");
    }
    if (!S_ISREG(st.st_mode)) {
        ::close(fd);
        return inputError(path, "is not a regular file");
    }
    MappedFile file;
    if (st.st_size > 0) {
        // MAP_POPULATE reads the pages in one go: the parsers touch every byte anyway.
        void* data =
            ::mmap(nullptr, size_t(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
        if (data == MAP_FAILED) {
            ::close(fd);
            return inputError(path, "cannot read file");
        }
        file.mData = static_cast<const char*>(data);
        file.mSize = size_t(st.st_size);
    }
    ::close(fd);
    return file;
}

MappedFile::MappedFile(MappedFile&& other) noexcept
    : mData(std::exchange(other.mData, nullptr)), mSize(std::exchange(other.mSize, 0)) {}

MappedFile& MappedFile::operator=(MappedFile&& other) noexcept {
    if (this != &other) {
        if (mData) ::munmap(const_cast<char*>(mData), mSize);
        mData = std::exchange(other.mData, nullptr);
        mSize = std::exchange(other.mSize, 0);
    }
    return *this;
}

MappedFile::~MappedFile() {
    if (mData) ::munmap(const_cast<char*>(mData), mSize);
}

} // namespace meso
