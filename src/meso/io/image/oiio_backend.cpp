#include <meso/io/image/oiio_backend.h>

#include <meso/io/image/exr_header.h>
#include <meso/io/isolation/image_reader_process.h>
#include <meso/io/isolation/module_loader.h>

#include <cstdlib>
#include <string_view>

// Defined where a program links the module's source itself (the fuzz targets): then no module
// is loaded. The module proper keeps its copy to itself (RTLD_LOCAL), so this stays null in meso.
extern "C" const meso::OiioBackend* meso_oiio_backend() __attribute__((weak));

namespace meso {

Result<const OiioBackend*> oiioBackend(const std::string& pathForErrors) {
    if (meso_oiio_backend) return meso_oiio_backend();
#ifdef MESO_OIIO_MODULE_BUILD_PATH
    const char* buildPath = MESO_OIIO_MODULE_BUILD_PATH;
#else
    const char* buildPath = nullptr;
#endif
    const LoadedModule& loaded = loadModule(
        {"meso_oiio.so", "meso_oiio_backend", "MESO_OIIO_MODULE", buildPath, "OpenImageIO"},
        kOiioBackendVersion);
    if (!loaded.table) return Error{pathForErrors, {}, loaded.problem, ErrorKind::kMissingFeature};
    return static_cast<const OiioBackend*>(loaded.table);
}

namespace {

// A program that links the module's source reads in its own process unless $MESO_IMAGE_READER
// names a reader (the fuzz target replays its findings through one that way).
bool readInProcess() {
    static const bool inProcess = [] {
        const char* choice = std::getenv("MESO_IMAGE_READER");
        if (choice && std::string_view(choice) == "in-process") return true;
        return meso_oiio_backend && !(choice && *choice);
    }();
    return inProcess;
}

} // namespace

namespace {

// The reader's reply, the file's error as its own.
Result<ImageReply> readerReply(ImageReaderOp op, const std::string& path, int descriptor = -1) {
    Result<ImageReply> reply = askImageReader(op, path, 0, PixelCopy::kDirect, descriptor);
    if (reply && reply->error) return *reply->error;
    return reply;
}

} // namespace

Result<LoadedImage> readImageThroughOiio(const std::string& path, int descriptor) {
    MESO_TRY(checkExrHeaderFile(path));
    if (readInProcess()) {
        const Result<const OiioBackend*> backend = oiioBackend(path);
        if (!backend) return backend.error();
        return (*backend)->readImage(path);
    }
    // askImageReader hands back exactly one image for kReadImage.
    Result<ImageReply> reply = descriptor >= 0
                                   ? readerReply(ImageReaderOp::kReadDescriptor, path, descriptor)
                                   : readerReply(ImageReaderOp::kReadImage, path);
    if (!reply) return reply.error();
    return LoadedImage{std::move(reply->images[0]), std::move(reply->info), {}};
}

Result<std::vector<Image>> readLevelsThroughOiio(const std::string& path) {
    MESO_TRY(checkExrHeaderFile(path));
    if (readInProcess()) {
        const Result<const OiioBackend*> backend = oiioBackend(path);
        if (!backend) return backend.error();
        return (*backend)->readLevels(path);
    }
    Result<ImageReply> reply = readerReply(ImageReaderOp::kReadLevels, path);
    if (!reply) return reply.error();
    return std::move(reply->images);
}

} // namespace meso
