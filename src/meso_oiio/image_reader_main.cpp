// meso-image-reader: decodes the images meso reads through OpenImageIO, in a process of its own
// (io/isolation/image_reader_process.h). Requests arrive on descriptor 0 (a socket), each as a
// 64-bit length and an encoded request (io/isolation/image_stream.h); each reply is a length and a
// header on the same socket. It starts by sending kImageReaderHello. The reply's images stay here,
// for meso to copy, until it releases them; on kCopyPixels they are written from offset 0 of the
// shared memory file on descriptor 3. A kReadDescriptor request brings the file's descriptor
// with it (an image meso holds in memory), read through /proc/self/fd. It ends when meso closes
// the socket.
#include <meso/io/isolation/descriptor_io.h>
#include <meso/io/mesh/assimp_backend.h>
#include <meso/io/mesh/mesh_stream.h>
#include <meso/io/isolation/image_stream.h>
#include <meso/io/image/oiio_backend.h>

#include <csignal>
#include <cerrno>
#include <cstdint>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace {

// The test requests (crash, hang, crash on release) are answered only by the build the tests
// use, meso-image-reader-test.
#ifdef MESO_READER_TEST_REQUESTS
constexpr bool kTestRequests = true;
#else
constexpr bool kTestRequests = false;
#endif

// A received descriptor, closed once its request is answered.
struct Descriptor {
    int fd;
    explicit Descriptor(int f) : fd(f) {}
    Descriptor(const Descriptor&) = delete;
    Descriptor& operator=(const Descriptor&) = delete;
    ~Descriptor() {
        if (fd >= 0) ::close(fd);
    }
};

// `path` names the file in errors where `opened` (the path the file is read from) differs.
void nameAs(meso::Error& error, const std::string& opened, const std::string& path) {
    if (opened == path) return;
    for (std::string* text : {&error.file, &error.problem, &error.place})
        for (size_t at = 0; (at = text->find(opened, at)) != std::string::npos; at += path.size())
            text->replace(at, opened.size(), path);
}

meso::ImageReply answer(meso::ImageReaderOp op, const std::string& path,
                        const std::string& opened) {
    meso::ImageReply reply;
    // OpenImageIO's ~260 libraries load at the first image, not at the start: a reader that
    // serves meshes only never loads them.
    const meso::Result<const meso::OiioBackend*> loadedBackend = meso::oiioBackend(path);
    if (!loadedBackend) {
        reply.error = loadedBackend.error();
        return reply;
    }
    const meso::OiioBackend* backend = *loadedBackend;
    if (op == meso::ImageReaderOp::kReadImage || op == meso::ImageReaderOp::kReadDescriptor) {
        meso::Result<meso::LoadedImage> loaded = backend->readImage(opened);
        if (!loaded) {
            reply.error = loaded.error();
            nameAs(*reply.error, opened, path);
            return reply;
        }
        reply.info = std::move(loaded->info);
        reply.images.push_back(std::move(loaded->image));
        return reply;
    }
    meso::Result<std::vector<meso::Image>> levels = backend->readLevels(opened);
    if (!levels)
        reply.error = levels.error();
    else
        reply.images = std::move(*levels);
    return reply;
}

// A mesh through Assimp, loaded here on the first mesh request: the file at `path`, or the
// file open on `fd` (its bytes read whole; `path` names it), its importer chosen by `format`.
meso::ImageReply answerMesh(const std::string& path, const std::string& format, int fd) {
    meso::ImageReply reply;
    const meso::Result<const meso::AssimpBackend*> backend = meso::assimpBackend(path);
    if (!backend) {
        reply.error = backend.error();
        return reply;
    }
    meso::Result<meso::Mesh> mesh = [&]() -> meso::Result<meso::Mesh> {
        if (fd < 0) return (*backend)->readMesh(path);
        struct stat about {};
        if (::fstat(fd, &about) != 0) return meso::inputError(path, "cannot read the mesh");
        std::vector<char> bytes(size_t(about.st_size));
        for (size_t at = 0; at < bytes.size();) {
            const ssize_t n = ::pread(fd, bytes.data() + at, bytes.size() - at, off_t(at));
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) return meso::inputError(path, "cannot read the mesh");
            at += size_t(n);
        }
        return (*backend)->readMeshFromMemory(bytes, format, path);
    }();
    if (mesh)
        if (meso::Status valid = meso::validateMesh(*mesh, path); !valid) mesh = valid.error();
    if (!mesh)
        reply.error = mesh.error();
    else
        reply.mesh = meso::encodeMesh(*mesh);
    return reply;
}

} // namespace

int main() {
    constexpr int kSocket = 0, kPixels = 3;
    meso::ImageReply held; // the last reply, until meso has its pixels
    bool crashOnRelease = false;
    const uint64_t hello = meso::kImageReaderHello;
    if (!meso::sendAll(kSocket, reinterpret_cast<const char*>(&hello), sizeof hello)) return 0;
    for (;;) {
        uint64_t size = 0;
        int received = -1; // a kReadDescriptor request's file
        if (meso::receiveAllWithDescriptor(kSocket, reinterpret_cast<char*>(&size), sizeof size,
                                           received) != meso::Receive::kDone ||
            size > (1u << 20))
            return 0;
        const Descriptor file(received);
        std::vector<char> request(size);
        meso::ImageReaderOp op{};
        std::string path, format;
        if (meso::receiveAll(kSocket, request.data(), request.size()) != meso::Receive::kDone ||
            !meso::decodeImageRequest(request, op, path, format))
            return 1;
        if (op == meso::ImageReaderOp::kCopyPixels) {
            const char done = meso::writeReplyPayload(kPixels, held) ? 1 : 0;
            if (!meso::sendAll(kSocket, &done, 1)) return 0;
            continue;
        }
        // Freed before the answer: a heap a codec damaged shows here, charged to its file.
        held = {};
        if (op == meso::ImageReaderOp::kRelease && crashOnRelease) std::raise(SIGSEGV);
        if (op == meso::ImageReaderOp::kRelease) {
            const char done = 1;
            if (!meso::sendAll(kSocket, &done, 1)) return 0;
            continue;
        }
        const bool testRequest = op == meso::ImageReaderOp::kCrashForTest ||
                                 op == meso::ImageReaderOp::kHangForTest ||
                                 op == meso::ImageReaderOp::kCrashOnReleaseForTest;
        if (testRequest && !kTestRequests) {
            // The installed reader takes none: its tests use a build of their own.
            held.error = meso::usageError(path, "meso-image-reader takes no test requests");
        } else {
            if (op == meso::ImageReaderOp::kCrashForTest) std::raise(SIGSEGV);
            if (op == meso::ImageReaderOp::kHangForTest)
                for (;;) ::pause();
            crashOnRelease = op == meso::ImageReaderOp::kCrashOnReleaseForTest;
            const bool withDescriptor = op == meso::ImageReaderOp::kReadDescriptor ||
                                        op == meso::ImageReaderOp::kReadMeshDescriptor;
            if (withDescriptor && file.fd < 0) return 1;
            const std::string opened = op == meso::ImageReaderOp::kReadDescriptor
                                           ? "/proc/self/fd/" + std::to_string(file.fd)
                                           : path;
            if (op == meso::ImageReaderOp::kReadMesh ||
                op == meso::ImageReaderOp::kReadMeshDescriptor)
                held = answerMesh(path, format, withDescriptor ? file.fd : -1);
            else
                held = answer(crashOnRelease ? meso::ImageReaderOp::kReadImage : op, path, opened);
        }
        const std::vector<char> header = meso::encodeImageReplyHeader(held);
        const uint64_t headerSize = header.size();
        if (!meso::sendAll(kSocket, reinterpret_cast<const char*>(&headerSize),
                           sizeof headerSize) ||
            !meso::sendAll(kSocket, header.data(), header.size()))
            return 0;
    }
}
