// meso-image-reader: decodes the images meso reads through OpenImageIO, in a process of its own
// (io/image_reader_process.h). Requests arrive on descriptor 0 (a socket), each as a 64-bit
// length and an encoded request (io/image_stream.h); each reply is a length and a header on
// the same socket. The reply's images stay here, for meso to copy, until it releases them or
// asks for the next file; on kCopyPixels they are written from offset 0 of the shared memory
// file on descriptor 3. It ends when meso closes the socket.
#include <meso/io/image_stream.h>
#include <meso/io/oiio_backend.h>

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <sys/socket.h>
#include <unistd.h>

extern "C" const meso::OiioBackend* meso_oiio_backend();

namespace {

bool receiveAll(int fd, char* data, size_t size) {
    while (size > 0) {
        const ssize_t n = ::recv(fd, data, size, 0);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        data += n, size -= size_t(n);
    }
    return true;
}

bool sendAll(int fd, const char* data, size_t size) {
    while (size > 0) {
        const ssize_t n = ::send(fd, data, size, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        data += n, size -= size_t(n);
    }
    return true;
}

bool writePixels(int fd, const std::vector<meso::Image>& images) {
    off_t offset = 0;
    for (const meso::Image& image : images) {
        const char* in = reinterpret_cast<const char*>(image.data());
        size_t size = image.values().size() * sizeof(float);
        while (size > 0) {
            const ssize_t n = ::pwrite(fd, in, size, offset);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) return false;
            in += n, size -= size_t(n), offset += n;
        }
    }
    return true;
}

meso::ImageReply answer(meso::ImageReaderOp op, const std::string& path) {
    const meso::OiioBackend* backend = meso_oiio_backend();
    meso::ImageReply reply;
    if (op == meso::ImageReaderOp::kReadImage) {
        meso::Result<meso::LoadedImage> loaded = backend->readImage(path);
        if (!loaded) {
            reply.error = loaded.error();
            return reply;
        }
        reply.info = std::move(loaded->info);
        reply.images.push_back(std::move(loaded->image));
        return reply;
    }
    meso::Result<std::vector<meso::Image>> levels = backend->readLevels(path);
    if (!levels)
        reply.error = levels.error();
    else
        reply.images = std::move(*levels);
    return reply;
}

} // namespace

int main() {
    constexpr int kSocket = 0, kPixels = 3;
    meso::ImageReply held; // the last reply, until meso has its pixels
    for (;;) {
        uint64_t size = 0;
        if (!receiveAll(kSocket, reinterpret_cast<char*>(&size), sizeof size) || size > (1u << 20))
            return 0;
        std::vector<char> request(size);
        meso::ImageReaderOp op{};
        std::string path;
        if (!receiveAll(kSocket, request.data(), request.size()) ||
            !meso::decodeImageRequest(request, op, path))
            return 1;
        if (op == meso::ImageReaderOp::kCopyPixels) {
            const char done = writePixels(kPixels, held.images) ? 1 : 0;
            if (!sendAll(kSocket, &done, 1)) return 0;
            continue;
        }
        held = {};
        if (op == meso::ImageReaderOp::kRelease) continue;
        if (op == meso::ImageReaderOp::kCrashForTest) std::raise(SIGSEGV);
        if (op == meso::ImageReaderOp::kHangForTest)
            for (;;) ::pause();
        held = answer(op, path);
        const std::vector<char> header = meso::encodeImageReplyHeader(held);
        const uint64_t headerSize = header.size();
        if (!sendAll(kSocket, reinterpret_cast<const char*>(&headerSize), sizeof headerSize) ||
            !sendAll(kSocket, header.data(), header.size()))
            return 0;
    }
}
