#include <meso/io/isolation/image_reader_process.h>

#include <meso/core/parallel.h>
#include <meso/io/isolation/reader_errors.h>
#include <meso/io/isolation/descriptor_io.h>
#include <meso/io/isolation/module_loader.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <deque>
#include <mutex>
#include <thread>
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
constexpr const char* kImporterName = "the Assimp importer"; // the reader, as a mesh's errors say

bool isMeshRequest(ImageReaderOp op) {
    return op == ImageReaderOp::kReadMesh || op == ImageReaderOp::kReadMeshDescriptor;
}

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
    int served = 0; // files it has answered
    Descriptor socket;
    Descriptor pixels;
};

// The readers of this process, one per request in flight up to the core count, each with the
// lock its requests take turns on. meso itself never forks; a program that embeds it may (Python's
// multiprocessing): such a fork waits for the requests in flight, and the child starts with no
// readers (its parent's descriptors closed, so the parent's readers still end when the parent
// closes its ends).
struct ReaderSlot {
    std::mutex mutex;
    ReaderProcess reader;
};

struct ReaderPool {
    std::mutex mutex;             // guards `slots` and `next`
    std::deque<ReaderSlot> slots; // a deque: slots never move
    size_t next = 0;              // where a request waits when every reader is busy
};

ReaderPool& readerPool() {
    static ReaderPool* pool = [] {
        auto* created = new ReaderPool; // never destroyed: readers outlive static destruction
        ::pthread_atfork(
            [] {
                readerPool().mutex.lock();
                for (ReaderSlot& slot : readerPool().slots) slot.mutex.lock();
            },
            [] {
                for (ReaderSlot& slot : readerPool().slots) slot.mutex.unlock();
                readerPool().mutex.unlock();
            },
            [] {
                for (ReaderSlot& slot : readerPool().slots) {
                    slot.reader.socket.reset();
                    slot.reader.pixels.reset();
                    slot.reader = ReaderProcess{};
                    slot.mutex.unlock();
                }
                readerPool().mutex.unlock();
            });
        return created;
    }();
    return *pool;
}

// A free reader's slot, locked: an idle one, else a new one while there are fewer than cores,
// else the next busy one in turn (waited for).
ReaderSlot& acquireReader() {
    ReaderPool& pool = readerPool();
    std::unique_lock<std::mutex> lock(pool.mutex);
    for (ReaderSlot& slot : pool.slots)
        if (slot.mutex.try_lock()) return slot;
    const size_t most = std::max(1u, std::thread::hardware_concurrency());
    if (pool.slots.size() < most) {
        ReaderSlot& slot = pool.slots.emplace_back();
        slot.mutex.lock();
        return slot;
    }
    ReaderSlot& slot = pool.slots[pool.next++ % pool.slots.size()];
    lock.unlock();
    slot.mutex.lock();
    return slot;
}

// `descriptor` (where not -1) travels with the request's first byte.
bool sendRequest(int fd, ImageReaderOp op, const std::string& path, int descriptor = -1,
                 const std::string& format = {}) {
    const std::vector<char> request = encodeImageRequest(op, path, format);
    const uint64_t size = request.size();
    const char* sizeBytes = reinterpret_cast<const char*>(&size);
    return (descriptor >= 0 ? sendAllWithDescriptor(fd, sizeBytes, sizeof size, descriptor)
                            : sendAll(fd, sizeBytes, sizeof size)) &&
           sendAll(fd, request.data(), request.size());
}

// The pixels straight out of the reader's images: one copy, into pages the images need anyway.
// In blocks on every core: where the kernel has no huge pages free, faulting in meso's pages
// costs more than the copy.
bool copyFromReader(pid_t pid, ImageReply& reply) {
    constexpr size_t kBlockBytes = size_t(8) << 20;
    // Every image's pixels, then the mesh's bytes.
    for (size_t i = 0; i <= reply.images.size(); ++i) {
        const bool mesh = i == reply.images.size();
        char* const out =
            mesh ? reply.mesh.data() : reinterpret_cast<char*>(reply.images[i].data());
        const uint64_t from = mesh ? reply.meshAddress : reply.pixelAddresses[i];
        const size_t bytes =
            mesh ? reply.mesh.size() : reply.images[i].values().size() * sizeof(float);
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

Result<ReaderProcess> startReader(const std::string& path,
                                  std::chrono::steady_clock::time_point deadline) {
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
                     ErrorKind::kMissingFeature};
    int ends[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0)
        return inputError(path, "cannot start " + std::string(kReaderName));
    ReaderProcess reader;
    reader.socket.reset(highDescriptor(ends[0]));
    Descriptor childEnd(highDescriptor(ends[1]));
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
    // Nothing else of this process's: no other descriptors, no blocked or ignored signals.
    posix_spawn_file_actions_addclosefrom_np(&actions, 4);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t signals;
    sigemptyset(&signals);
    posix_spawnattr_setsigmask(&attributes, &signals);
    sigfillset(&signals);
    posix_spawnattr_setsigdefault(&attributes, &signals);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    const std::string programText = program.string();
    char* argv[] = {const_cast<char*>(programText.c_str()), nullptr};
    const int failed =
        ::posix_spawn(&reader.pid, programText.c_str(), &actions, &attributes, argv, environ);
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
    // Only the reader holds its end: its exit must reach this one as the end of the stream.
    childEnd.reset();
    if (failed != 0)
        return inputError(path,
                          "cannot start " + std::string(kReaderName) + " (" + programText + ")");
    // Its hello says it runs and speaks this build's protocol: a reader that cannot start (a
    // library missing) or belongs to another build is this machine's problem, not the file's.
    uint64_t hello = 0;
    const Receive received =
        receiveAll(reader.socket.fd, reinterpret_cast<char*>(&hello), sizeof hello, deadline);
    if (received == Receive::kDone && hello == kImageReaderHello) return reader;
    ::kill(reader.pid, SIGKILL);
    int status = 0;
    while (::waitpid(reader.pid, &status, 0) < 0 && errno == EINTR) {
    }
    std::string why = "did not start in time";
    if (received == Receive::kDone)
        why = "belongs to another meso build";
    else if (received == Receive::kFailed && WIFEXITED(status))
        why = "could not start (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
    else if (received == Receive::kFailed && WIFSIGNALED(status))
        why = std::string("could not start (") + strsignal(WTERMSIG(status)) + ")";
    return Error{
        path, {}, "meso's image reader " + programText + " " + why, ErrorKind::kMissingFeature};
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
Error readerLost(ReaderProcess& reader, const std::string& path, int& status, const char* name) {
    ::kill(reader.pid, SIGKILL);
    status = 0;
    pid_t waited = 0;
    while ((waited = ::waitpid(reader.pid, &status, 0)) < 0 && errno == EINTR) {
    }
    reader.pid = -1;
    stopReader(reader);
    if (waited > 0 && WIFSIGNALED(status)) return readerCrashError(path, name, status);
    return inputError(path, std::string(name) + " failed on this file");
}

struct Exchange {
    ImageReaderOp op;
    const std::string& path;    // as the caller named it, for errors
    const std::string absolute; // as the reader gets it
    double timeoutSeconds;
    PixelCopy copy;
    int descriptor;     // the file's, sent with a kReadDescriptor request; else -1
    std::string format; // a mesh request's extension
    const char* name;   // the reader, in errors: "the image reader", "the Assimp importer"
};

// The reader's words about `absolute` name the file as the caller did.
void nameAsCaller(Error& error, const Exchange& exchange) {
    if (exchange.absolute.empty() || exchange.absolute == exchange.path) return;
    if (error.file == exchange.absolute) error.file = exchange.path;
    for (std::string* text : {&error.problem, &error.place})
        for (size_t at = 0; (at = text->find(exchange.absolute, at)) != std::string::npos;
             at += exchange.path.size())
            text->replace(at, exchange.absolute.size(), exchange.path);
}

// One request and its reply, with a reader started first where none runs; `crashed` says
// whether the reader died of a signal on the way.
Result<ImageReply> exchangeWithReader(ReaderProcess& reader, const Exchange& exchange,
                                      bool& crashed) {
    const std::string& path = exchange.path;
    crashed = false;
    const auto lost = [&]() -> Error {
        int status = 0;
        Error why = readerLost(reader, path, status, exchange.name);
        crashed = WIFSIGNALED(status);
        return why;
    };
    const auto timedOut = [&]() -> Error {
        stopReader(reader);
        return readerTimeoutError(path, exchange.name, exchange.timeoutSeconds);
    };
    // A reader left from an earlier file may have been ended from outside: one fresh start.
    for (int attempt = 0;; ++attempt) {
        if (reader.pid < 0) {
            // A start has its own minute, however short the file's time.
            Result<ReaderProcess> started =
                startReader(path, std::chrono::steady_clock::now() + std::chrono::seconds(60));
            if (!started) return started.error();
            reader = std::move(*started);
        }
        if (sendRequest(reader.socket.fd, exchange.op, exchange.absolute, exchange.descriptor,
                        exchange.format))
            break;
        if (attempt > 0) return lost();
        stopReader(reader);
    }
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(exchange.timeoutSeconds));
    uint64_t headerSize = 0;
    Receive received = receiveAll(reader.socket.fd, reinterpret_cast<char*>(&headerSize),
                                  sizeof headerSize, deadline);
    std::vector<char> header;
    // A header is names and sizes: kilobytes. More is a reader gone wrong.
    if (received == Receive::kDone && headerSize > (uint64_t(16) << 20))
        received = Receive::kFailed;
    if (received == Receive::kDone) {
        header.resize(size_t(headerSize));
        received = receiveAll(reader.socket.fd, header.data(), header.size(), deadline);
    }
    if (received == Receive::kTimedOut) return timedOut();
    if (received == Receive::kFailed) return lost();
    Result<ImageReply> reply = decodeImageReplyHeader(header, path);
    if (!reply) {
        stopReader(reader);
        return reply.error();
    }
    if (reply->error) nameAsCaller(*reply->error, exchange);
    const size_t expected = exchange.op == ImageReaderOp::kReadLevels ? kMaxReplyImages : 1;
    const bool shaped =
        isMeshRequest(exchange.op)
            ? reply->images.empty() && !reply->mesh.empty()
            : reply->mesh.empty() && !reply->images.empty() && reply->images.size() <= expected;
    if (!reply->error && !shaped) {
        stopReader(reader);
        return inputError(path, std::string(exchange.name) + " handed back a damaged reply");
    }
    const bool direct =
        exchange.copy == PixelCopy::kDirect && !reply->error && copyFromReader(reader.pid, *reply);
    if (!reply->error && !direct) {
        // Where reading another process's memory is not allowed: the shared memory file.
        char done = 0;
        received = sendRequest(reader.socket.fd, ImageReaderOp::kCopyPixels, {})
                       ? receiveAll(reader.socket.fd, &done, 1, deadline)
                       : Receive::kFailed;
        if (received == Receive::kTimedOut) return timedOut();
        if (received == Receive::kFailed) return lost();
        const bool pixelsRead = done == 1 && readReplyPayload(reader.pixels.fd, *reply);
        // The pages go back at once; the reader grows the file again for the next image.
        if (::ftruncate(reader.pixels.fd, 0) != 0 || !pixelsRead) {
            stopReader(reader);
            return inputError(path, std::string(exchange.name) + " handed back a damaged reply");
        }
    }
    // The reader frees the file's images and answers: a heap that its codec damaged shows
    // there, and the crash is this file's.
    char released = 0;
    received = sendRequest(reader.socket.fd, ImageReaderOp::kRelease, {})
                   ? receiveAll(reader.socket.fd, &released, 1, deadline)
                   : Receive::kFailed;
    if (received == Receive::kTimedOut) return timedOut();
    if (received == Receive::kFailed || released != 1) return lost();
    ++reader.served;
    return reply;
}

} // namespace

Result<ImageReply> askImageReader(ImageReaderOp op, const std::string& path, double timeoutSeconds,
                                  PixelCopy copy, int descriptor, const std::string& format) {
    ReaderSlot& slot = acquireReader();
    const std::lock_guard<std::mutex> lock(slot.mutex, std::adopt_lock);
    ReaderProcess& reader = slot.reader;
    if (timeoutSeconds <= 0) timeoutSeconds = defaultReaderTimeout(path);
    // The reader keeps the directory it started in: it gets the full path, and its errors name
    // the file as the caller did.
    std::error_code error;
    const std::filesystem::path full = std::filesystem::absolute(path, error);
    const bool withDescriptor =
        op == ImageReaderOp::kReadDescriptor || op == ImageReaderOp::kReadMeshDescriptor;
    const Exchange exchange{op,
                            path,
                            error ? path : full.string(),
                            timeoutSeconds,
                            copy,
                            withDescriptor ? descriptor : -1,
                            format,
                            isMeshRequest(op) ? kImporterName : kReaderName};
    // A crash in a reader that had served other files may be their damage showing late: the
    // file is tried once more in a fresh reader before it is blamed.
    const bool servedBefore = reader.pid > 0 && reader.served > 0;
    bool crashed = false;
    Result<ImageReply> reply = exchangeWithReader(reader, exchange, crashed);
    if (crashed && servedBefore) reply = exchangeWithReader(reader, exchange, crashed);
    return reply;
}

} // namespace meso
