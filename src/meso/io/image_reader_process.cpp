#include <meso/io/image_reader_process.h>

#include <meso/core/parallel.h>
#include <meso/io/child_reader.h>
#include <meso/io/descriptor_io.h>
#include <meso/io/module_loader.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <mutex>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>

extern char** environ;

namespace meso {

namespace {

constexpr const char* kReaderName = "the image reader";

// A descriptor closed when it goes out of scope.
struct Descriptor {
    int fd = -1;
    Descriptor() = default;
    explicit Descriptor(int f) : fd(f) {}
    Descriptor(Descriptor&& other) noexcept : fd(std::exchange(other.fd, -1)) {}
    Descriptor& operator=(Descriptor&& other) noexcept {
        if (this != &other) reset(std::exchange(other.fd, -1));
        return *this;
    }
    ~Descriptor() { reset(); }
    void reset(int f = -1) {
        if (fd >= 0) ::close(fd);
        fd = f;
    }
};

// The reader: its process, the socket it takes requests on, and the shared memory file it
// writes pixels into (its descriptors 0 and 3).
struct ReaderProcess {
    pid_t pid = -1;
    pid_t owner = -1; // the process that started it
    Descriptor socket;
    Descriptor pixels;
};

bool sendRequest(int fd, ImageReaderOp op, const std::string& path) {
    const std::vector<char> request = encodeImageRequest(op, path);
    const uint64_t size = request.size();
    return sendAll(fd, reinterpret_cast<const char*>(&size), sizeof size) &&
           sendAll(fd, request.data(), request.size());
}

// The pixels straight out of the reader's images: one copy, into pages the images need anyway.
// In blocks on every core: where the kernel has no huge pages free, faulting in meso's pages
// costs more than the copy.
bool copyFromReader(pid_t pid, ImageReply& reply) {
    constexpr size_t kBlockBytes = size_t(8) << 20;
    for (size_t i = 0; i < reply.images.size(); ++i) {
        char* const out = reinterpret_cast<char*>(reply.images[i].data());
        const uint64_t from = reply.pixelAddresses[i];
        const size_t bytes = reply.images[i].values().size() * sizeof(float);
        std::atomic<bool> failed = false;
        parallelFor((bytes + kBlockBytes - 1) / kBlockBytes, 1, [&](size_t first, size_t last) {
            for (size_t block = first; block < last && !failed; ++block) {
                size_t at = block * kBlockBytes;
                const size_t end = std::min(bytes, at + kBlockBytes);
                while (at < end) {
                    const iovec local{out + at, end - at};
                    const iovec remote{reinterpret_cast<void*>(uintptr_t(from + at)), end - at};
                    const ssize_t n = ::process_vm_readv(pid, &local, 1, &remote, 1, 0);
                    if (n <= 0) {
                        failed = true;
                        return;
                    }
                    at += size_t(n);
                }
            }
        });
        if (failed) return false;
    }
    return true;
}

// A descriptor number of at least 10, so that the reader's 0 and 3 can be set from it.
int highDescriptor(int fd) {
    if (fd < 0) return fd;
    const int high = ::fcntl(fd, F_DUPFD_CLOEXEC, 10);
    ::close(fd);
    return high;
}

Result<ReaderProcess> startReader(const std::string& path) {
#ifdef MESO_IMAGE_READER_BUILD_PATH
    const char* buildPath = MESO_IMAGE_READER_BUILD_PATH;
#else
    const char* buildPath = nullptr;
#endif
    std::string tried;
    const std::filesystem::path program = findModuleFile(
        {"meso-image-reader", "", "MESO_IMAGE_READER", buildPath, "OpenImageIO"}, tried);
    if (program.empty())
        return Error{path,
                     {},
                     "this format needs meso's image reader, meso-image-reader, which is not "
                     "installed (looked in " +
                         tried + ")",
                     ExitCode::kMissingFeature};
    int ends[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0)
        return inputError(path, "cannot start " + std::string(kReaderName));
    ReaderProcess reader;
    reader.owner = ::getpid();
    reader.socket.reset(highDescriptor(ends[0]));
    const Descriptor childEnd(highDescriptor(ends[1]));
    reader.pixels.reset(highDescriptor(::memfd_create("meso-image-pixels", MFD_CLOEXEC)));
    if (reader.socket.fd < 0 || childEnd.fd < 0 || reader.pixels.fd < 0)
        return inputError(path, "cannot start " + std::string(kReaderName));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, childEnd.fd, 0);
    posix_spawn_file_actions_adddup2(&actions, reader.pixels.fd, 3);
    // The codecs' own messages would break the one-line error rule: they go nowhere.
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    const std::string programText = program.string();
    char* argv[] = {const_cast<char*>(programText.c_str()), nullptr};
    const int failed =
        ::posix_spawn(&reader.pid, programText.c_str(), &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    if (failed != 0)
        return inputError(path,
                          "cannot start " + std::string(kReaderName) + " (" + programText + ")");
    return reader;
}

void stopReader(ReaderProcess& reader) {
    if (reader.pid > 0) {
        ::kill(reader.pid, SIGKILL);
        while (::waitpid(reader.pid, nullptr, 0) < 0 && errno == EINTR) {
        }
    }
    reader = ReaderProcess{};
}

// Why the reader stopped answering: the signal it died of, or an exit. Killed first, in case
// it still runs: a reader already dead keeps the status it died with.
Error readerLost(ReaderProcess& reader, const std::string& path) {
    ::kill(reader.pid, SIGKILL);
    int status = 0;
    pid_t waited = 0;
    while ((waited = ::waitpid(reader.pid, &status, 0)) < 0 && errno == EINTR) {
    }
    reader.pid = -1;
    stopReader(reader);
    if (waited > 0 && WIFSIGNALED(status)) return childCrashError(path, kReaderName, status);
    return inputError(path, std::string(kReaderName) + " failed on this file");
}

} // namespace

Result<ImageReply> askImageReader(ImageReaderOp op, const std::string& path, double timeoutSeconds,
                                  PixelCopy copy) {
    static std::mutex mutex;
    static ReaderProcess reader;
    const std::lock_guard<std::mutex> lock(mutex);
    if (timeoutSeconds <= 0) timeoutSeconds = defaultChildTimeout(path);
    // A process forked from the one that started the reader (a worker pool) must not talk to
    // it over the same socket: it starts its own, leaving its parent's untouched.
    if (reader.pid > 0 && reader.owner != ::getpid()) {
        reader.socket.reset();
        reader.pixels.reset();
        reader = ReaderProcess{};
    }
    // The reader keeps the directory it started in: it gets the full path, and its errors name
    // the file as the caller did.
    std::error_code error;
    const std::filesystem::path full = std::filesystem::absolute(path, error);
    const std::string absolute = error ? path : full.string();
    // A reader left from an earlier file may have been ended from outside: one fresh start.
    for (int attempt = 0;; ++attempt) {
        if (reader.pid < 0) {
            Result<ReaderProcess> started = startReader(path);
            if (!started) return started.error();
            reader = std::move(*started);
        }
        if (sendRequest(reader.socket.fd, op, absolute)) break;
        if (attempt > 0) return readerLost(reader, path);
        stopReader(reader);
    }
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(timeoutSeconds));
    uint64_t headerSize = 0;
    Receive received = receiveAll(reader.socket.fd, reinterpret_cast<char*>(&headerSize),
                                  sizeof headerSize, deadline);
    std::vector<char> header;
    if (received == Receive::kDone && headerSize > (uint64_t(1) << 30)) received = Receive::kFailed;
    if (received == Receive::kDone) {
        header.resize(size_t(headerSize));
        received = receiveAll(reader.socket.fd, header.data(), header.size(), deadline);
    }
    if (received == Receive::kTimedOut) {
        stopReader(reader);
        return childTimeoutError(path, kReaderName, timeoutSeconds);
    }
    if (received == Receive::kFailed) return readerLost(reader, path);
    Result<ImageReply> reply = decodeImageReplyHeader(header, path);
    if (!reply) {
        stopReader(reader);
        return reply.error();
    }
    if (reply->error && reply->error->file == absolute) reply->error->file = path;
    if (reply->error || (copy == PixelCopy::kDirect && copyFromReader(reader.pid, *reply))) {
        sendRequest(reader.socket.fd, ImageReaderOp::kRelease, {});
        return reply;
    }
    // Where reading another process's memory is not allowed: through the shared memory file.
    char done = 0;
    received = sendRequest(reader.socket.fd, ImageReaderOp::kCopyPixels, {})
                   ? receiveAll(reader.socket.fd, &done, 1, deadline)
                   : Receive::kFailed;
    if (received == Receive::kTimedOut) {
        stopReader(reader);
        return childTimeoutError(path, kReaderName, timeoutSeconds);
    }
    if (received == Receive::kFailed) return readerLost(reader, path);
    const bool pixelsRead = done == 1 && readImagePixels(reader.pixels.fd, reply->images);
    // The pages go back at once; the reader grows the file again for the next image.
    if (::ftruncate(reader.pixels.fd, 0) != 0 || !pixelsRead) {
        stopReader(reader);
        return inputError(path, std::string(kReaderName) + " handed back a damaged reply");
    }
    sendRequest(reader.socket.fd, ImageReaderOp::kRelease, {});
    return reply;
}

} // namespace meso
