#include <meso/io/isolation/image_stream.h>

#include <meso/io/byte_stream.h>

#include <cerrno>
#include <type_traits>
#include <unistd.h>

namespace meso {

namespace {

constexpr uint64_t kRequestMagic = 0x3171696f73656dull; // "mesoiq1"
constexpr uint64_t kReplyMagic = 0x3172696f73656dull;   // "mesoir1"

// Hands each image's values, then the mesh's bytes, in order, to step(bytes, at, left, offset),
// which moves what it can of bytes [at, at + left) of that range at file offset `offset` and
// says how many (pread, pwrite).
template <class Reply, class Step>
bool forEachPayloadRange(Reply& reply, Step step) {
    using Bytes = std::conditional_t<std::is_const_v<Reply>, const char*, char*>;
    off_t offset = 0;
    const auto move = [&](Bytes bytes, size_t size) {
        for (size_t at = 0; at < size;) {
            const ssize_t n = step(bytes, at, size - at, offset + off_t(at));
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) return false;
            at += size_t(n);
        }
        offset += off_t(size);
        return true;
    };
    for (auto& image : reply.images)
        if (!move(reinterpret_cast<Bytes>(image.data()), image.values().size() * sizeof(float)))
            return false;
    return move(reply.mesh.data(), reply.mesh.size());
}

} // namespace

std::vector<char> encodeImageRequest(ImageReaderOp op, const std::string& path,
                                     const std::string& format) {
    std::vector<char> out;
    ByteWriter w(out);
    w.count(kRequestMagic);
    w.raw(&op, sizeof op);
    w.string(path);
    w.string(format);
    return out;
}

bool decodeImageRequest(std::span<const char> bytes, ImageReaderOp& op, std::string& path,
                        std::string& format) {
    ByteReader r(bytes);
    uint64_t magic = 0;
    return r.count(magic) && magic == kRequestMagic && r.raw(&op, sizeof op) && r.string(path) &&
           r.string(format) && r.done();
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
    w.count(reply.mesh.size());
    w.count(uint64_t(reinterpret_cast<uintptr_t>(reply.mesh.data())));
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
    uint64_t meshBytes = 0;
    ok = ok && r.count(meshBytes) && r.count(reply.meshAddress) && meshBytes <= kMaxMeshReplyBytes;
    if (!ok || !r.done()) return damaged;
    reply.mesh.resize(size_t(meshBytes));
    info.bitsPerChannel = int(bits);
    info.isFloat = isFloat != 0;
    info.mipLevels = int(levels);
    return reply;
}

bool writeReplyPayload(int fd, const ImageReply& reply) {
    return forEachPayloadRange(reply, [&](const char* bytes, size_t at, size_t left, off_t offset) {
        return ::pwrite(fd, bytes + at, left, offset);
    });
}

bool readReplyPayload(int fd, ImageReply& reply) {
    return forEachPayloadRange(reply, [&](char* bytes, size_t at, size_t left, off_t offset) {
        return ::pread(fd, bytes + at, left, offset);
    });
}

} // namespace meso
