// The formats meso reaches through OpenImageIO (TIFF, TGA, OpenEXR, Radiance HDR, JPEG and
// whatever else OpenImageIO reads) live in a module, meso_oiio.so, that is loaded the first
// time such a file is read or written. Debian's OpenImageIO pulls in about 260 shared
// libraries whose loading costs about 0.4 s per process; a run that only touches PNG files
// (png_file.h) or meshes never pays it. Both sides are built from this tree by one compiler,
// so the table passes meso's own C++ types.
// A file goes to the one reader its signature names (TIFF, OpenEXR, JPEG, HDR), else to its
// extension's: never to every reader OpenImageIO has.
#pragma once

#include <meso/io/image/image_io.h>

#include <span>
#include <string>
#include <vector>

namespace meso {

// What to write: pixel type from the extension and bits (as writeImage documents); values
// already carry the sRGB curve where `options.space` asks for it.
struct OiioWriteRequest {
    std::string extension; // lower case, with the dot
    ImageWriteOptions options;
    bool mipChain = false; // tag each level with "meso:mip_level" and "meso:mip_levels"
    int firstLevel = 0;    // the levels' index in their chain
    int levelCount = 1;    // the chain's length
};

struct OiioBackend {
    int version;
    // Reads the first image as linear float32 (at most 4 channels) with no range or sRGB
    // processing. Refuses volumes, images over image_io.h's caps, and headers that claim more
    // pixels than their file can hold; the caller checks values.
    Result<LoadedImage> (*readImage)(const std::string& path);
    // Writes one image, or every level of a chain into one file (EXR mip levels, TIFF
    // subimages), to `temporaryPath`; errors name `reportedPath`.
    Status (*writeImage)(const std::string& temporaryPath, const std::string& reportedPath,
                         std::span<const Image> levels, const OiioWriteRequest& request);
    // Every mip level (or subimage) stored in one file.
    Result<std::vector<Image>> (*readLevels)(const std::string& path);
};

inline constexpr int kOiioBackendVersion = 1;

// The loaded module's table. Loads $MESO_OIIO_MODULE (a full path) where it is set; otherwise
// looks for meso_oiio.so in ../lib/meso/ beside the running executable, then in the build tree. An
// error of kind kMissingFeature, naming `pathForErrors`, if it is nowhere or does not load.
Result<const OiioBackend*> oiioBackend(const std::string& pathForErrors);

// Every reader's one way in: the file's first image or every level, once it passes the checks
// meso makes before OpenImageIO sees a file (checkExrHeaderFile of exr_header.h), decoded in
// meso's image reader process (image_reader_process.h). In meso's own process instead where the
// program links the module's source (the fuzz targets; unless $MESO_IMAGE_READER names a
// reader) or where $MESO_IMAGE_READER is "in-process".
// With a `descriptor` (a memory file whose /proc/self/fd path is `path`), the reader process
// reads the file through its own copy of the descriptor.
Result<LoadedImage> readImageThroughOiio(const std::string& path, int descriptor = -1);
Result<std::vector<Image>> readLevelsThroughOiio(const std::string& path);

} // namespace meso
