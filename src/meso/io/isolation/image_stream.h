// What the image reader process (image_reader_process.h) and meso say to each other: a request
// names a file, a reply carries the file's error or its images. A reply's header travels as a
// byte stream (byte_stream.h) with the address of each image's pixels in the reader, which meso
// copies straight into its own images (process_vm_readv: one copy, and no pages touched but
// the images'); where the system forbids that, the reader writes them into a shared memory
// file on request. The reader keeps the images until meso releases them. Both ends are the
// same build of meso.
#pragma once

#include <meso/core/image.h>
#include <meso/core/result.h>
#include <meso/io/image/image_io.h>

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace meso {

// The reader's first 8 bytes once it runs: this value, which changes with the protocol, so a
// reader of another meso build is told apart from a file it cannot read.
inline constexpr uint64_t kImageReaderHello = 0x3468696f73656dull; // "mesoih4"

// Most images one reply holds (a mip chain's levels).
inline constexpr size_t kMaxReplyImages = 64;

enum class ImageReaderOp : char {
    kReadImage = 'I',  // the first image (OiioBackend::readImage)
    kReadLevels = 'L', // every mip level (OiioBackend::readLevels)
    // The first image of the file whose descriptor comes with the request (SCM_RIGHTS): an
    // image held in memory (image_io.h's readImageBytes), never written to disk. The request's
    // path names it in the reply's errors.
    kReadDescriptor = 'D',
    // A mesh through Assimp (AssimpBackend, loaded in the reader): the file at the path, or
    // the file whose descriptor comes with the request, its importer chosen by the request's
    // format. The reply carries the Mesh's bytes and no image.
    kReadMesh = 'M',
    kReadMeshDescriptor = 'N',
    kCopyPixels = 'P', // the last reply's pixels into the shared memory file, then one byte
    kRelease = 'R',    // the last reply's images are freed, then one byte
    // For the tests of containment, answered only by the tests' build of the reader
    // (meso-image-reader-test; the installed one answers with an error): the reader ends by
    // SIGSEGV, never answers, or reads the image and ends by SIGSEGV when it is released.
    kCrashForTest = 'C',
    kHangForTest = 'H',
    kCrashOnReleaseForTest = 'X',
};

// `format`: a mesh request's format (its extension, ".fbx"), which Assimp picks its importer
// by; empty for images.
std::vector<char> encodeImageRequest(ImageReaderOp op, const std::string& path,
                                     const std::string& format = {});
// False on a malformed request.
bool decodeImageRequest(std::span<const char> bytes, ImageReaderOp& op, std::string& path,
                        std::string& format);

// A reply: an error, or the file's info and its images (one, or every level).
struct ImageReply {
    std::optional<Error> error;
    ImageFileInfo info;
    std::vector<Image> images;
    std::vector<uint64_t> pixelAddresses; // in the reader, one per image (header only)
    std::vector<char> mesh;               // a mesh request's Mesh (mesh_stream.h's bytes)
    uint64_t meshAddress = 0;             // in the reader (header only)
};

// Most bytes a mesh reply's Mesh may take: far past any mesh meso can bake (about 64 bytes a
// triangle, 16 G triangles), short of a damaged size.
inline constexpr uint64_t kMaxMeshReplyBytes = uint64_t(1) << 40;

// The header: everything but the pixels, with their addresses; in the shared memory file they
// follow in the images' order, each image's values as Image::values() holds them.
std::vector<char> encodeImageReplyHeader(const ImageReply& reply);
// The reply with its images sized (and zeroed) for the pixels still to be read, or an error
// naming `path` if the header is damaged (a reader that died while writing it).
Result<ImageReply> decodeImageReplyHeader(std::span<const char> bytes, const std::string& path);

// The reply's images' pixels, then its mesh bytes, into or out of the shared memory file `fd`
// from offset 0, in order.
bool writeReplyPayload(int fd, const ImageReply& reply);
bool readReplyPayload(int fd, ImageReply& reply);

} // namespace meso
