#include <meso/io/isolation/image_stream.h>

#include <meso/io/byte_stream.h>

#include <cerrno>
#include <unistd.h>

namespace meso {

namespace {

constexpr uint64_t kRequestMagic = 0x3171696f73656dull; // "mesoiq1"
constexpr uint64_t kReplyMagic = 0x3172696f73656dull;   // "mesoir1"

// Hands each image's values, in order, to step(image, at, left, offset), which moves what it can
// of bytes [at, at + left) of the image at file offset `offset` and says how many (pread, pwrite).
template <class Images, class Step>
bool forEachPixelRange(Images& images, Step step) {
    off_t offset = 0;
    for (auto& image : images) {
        const size_t size = image.values().size() * sizeof(float);
        for (size_t at = 0; at < size;) {
            const ssize_t n = step(image, at, size - at, offset + off_t(at));
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) return false;
            at += size_t(n);
        }
        offset += off_t(size);
    }
    return true;
}

} // namespace

std::vector<char> encodeImageRequest(ImageReaderOp op, const std::string& path) {
    std::vector<char> out;
    ByteWriter w(out);
    w.count(kRequestMagic);
    w.raw(&op, sizeof op);
    w.string(path);
    return out;
}

bool decodeImageRequest(std::span<const char> bytes, ImageReaderOp& op, std::string& path) {
    ByteReader r(bytes);
    uint64_t magic = 0;
    return r.count(magic) && magic == kRequestMagic && r.raw(&op, sizeof op) && r.string(path) &&
           r.done();
}

std::vector<char> encodeImageReplyHeader(const ImageReply& reply) {
    std::vector<char> out;
    ByteWriter w(out);
    w.count(kReplyMagic);
    w.count(reply.error ? 1 : 0);
    if (reply.error) {
        w.string(reply.error->file);
        w.string(reply.error->place);
        w.string(reply.error->problem);
        w.count(uint64_t(reply.error->kind));
        return out;
    }
    const ImageFileInfo& info = reply.info;
    w.string(info.format);
    w.count(uint64_t(info.bitsPerChannel));
    w.count(info.isFloat ? 1 : 0);
    w.string(info.colorSpaceTag);
    w.count(info.metadata.size());
    for (const auto& [key, value] : info.metadata) w.string(key), w.string(value);
    w.string(info.blockFormat);
    w.count(uint64_t(info.mipLevels));
    w.count(reply.images.size());
    for (const Image& image : reply.images) {
        w.count(uint64_t(image.width()));
        w.count(uint64_t(image.height()));
        w.count(uint64_t(image.channels()));
        w.count(uint64_t(reinterpret_cast<uintptr_t>(image.data())));
    }
    return out;
}

Result<ImageReply> decodeImageReplyHeader(std::span<const char> bytes, const std::string& path) {
    const Error damaged = inputError(path, "the image reader handed back a damaged reply");
    ByteReader r(bytes);
    ImageReply reply;
    uint64_t magic = 0, failed = 0;
    if (!r.count(magic) || magic != kReplyMagic || !r.count(failed)) return damaged;
    if (failed) {
        Error error;
        uint64_t code = 0;
        if (!r.string(error.file) || !r.string(error.place) || !r.string(error.problem) ||
            !r.count(code) || code > uint64_t(ErrorKind::kMissingFeature) || !r.done())
            return damaged;
        error.kind = ErrorKind(int(code));
        reply.error = std::move(error);
        return reply;
    }
    ImageFileInfo& info = reply.info;
    uint64_t bits = 0, isFloat = 0, entries = 0, levels = 0, count = 0;
    bool ok = r.string(info.format) && r.count(bits) && r.count(isFloat) &&
              r.string(info.colorSpaceTag) && r.count(entries) && entries <= bytes.size();
    for (uint64_t i = 0; ok && i < entries; ++i) {
        std::string key, value;
        ok = r.string(key) && r.string(value);
        info.metadata.emplace(std::move(key), std::move(value));
    }
    ok = ok && r.string(info.blockFormat) && r.count(levels) && r.count(count) &&
         count <= kMaxReplyImages && bits <= 64 && levels <= 64;
    uint64_t total = 0; // a chain's levels together hold less than 4/3 of its level 0
    for (uint64_t i = 0; ok && i < count; ++i) {
        uint64_t width = 0, height = 0, channels = 0, address = 0;
        ok = r.count(width) && r.count(height) && r.count(channels) && r.count(address) &&
             width >= 1 && height >= 1 && width <= uint64_t(kMaxImageSide) &&
             height <= uint64_t(kMaxImageSide) && channels >= 1 && channels <= 4 &&
             width * height * channels * 4 <= kMaxImageBytes &&
             (total += width * height * channels * 4) <= kMaxImageBytes / 3 * 4;
        if (ok) reply.images.emplace_back(int(width), int(height), int(channels));
        reply.pixelAddresses.push_back(address);
    }
    if (!ok || !r.done()) return damaged;
    info.bitsPerChannel = int(bits);
    info.isFloat = isFloat != 0;
    info.mipLevels = int(levels);
    return reply;
}

bool writeImagePixels(int fd, const std::vector<Image>& images) {
    return forEachPixelRange(images, [&](const Image& image, size_t at, size_t left, off_t offset) {
        return ::pwrite(fd, reinterpret_cast<const char*>(image.data()) + at, left, offset);
    });
}

bool readImagePixels(int fd, std::vector<Image>& images) {
    return forEachPixelRange(images, [&](Image& image, size_t at, size_t left, off_t offset) {
        return ::pread(fd, reinterpret_cast<char*>(image.data()) + at, left, offset);
    });
}

} // namespace meso
