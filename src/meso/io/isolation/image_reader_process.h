// The parsers meso cannot vouch for run in a reader process of its own, meso-image-reader: the
// image formats meso reaches through OpenImageIO (TIFF, OpenEXR, TGA, HDR, JPEG), whose codecs a
// damaged file can drive to write out of bounds (Debian 12 ships OpenEXR 3.1.5 and libtiff
// 4.5.0, both with heap overflows fixed in later releases), and every mesh format Assimp reads
// (mesh requests: Assimp has crashed, aborted and hung on damaged files). A crash, an abort or a
// hang there becomes one input Error naming the file, and meso goes on. This is meso's one
// isolation mechanism: meso never forks itself to run a parser.
//
// The reader is started (posix_spawn, so that no state of this process's threads is inherited)
// at the first such file and serves every later one; OpenImageIO's ~260 libraries and Assimp's
// parsers load in the reader instead of in meso. A reader that crashed or hung is killed and the
// next file starts a fresh one. Threads that read at once get a reader each, up to the core count,
// then take turns.
#pragma once

#include <meso/io/isolation/image_stream.h>

#include <string>
#include <vector>

namespace meso {

// The reader's reply for `path` (where it carries no error: one image for kReadImage, 1 to
// kMaxReplyImages for kReadLevels), or an input Error if the reader crashed, hung (past
// timeoutSeconds; 0: a minute plus two seconds per MB of file, as for meshes) or could not
// start; kMissingFeature if meso-image-reader is not installed. $MESO_IMAGE_READER names the
// reader's full path where it is set; otherwise it is looked for in ../lib/meso/ beside the
// running executable, then in the build tree.
// kDirect: out of the reader's memory, else through the shared memory file (image_stream.h);
// kSharedMemory: through the file only.
enum class PixelCopy { kDirect, kSharedMemory };

// For kReadDescriptor, `descriptor` is the file's (a memory file), sent to the reader with the
// request, and `path` names it in errors.
// Mesh requests (kReadMesh, kReadMeshDescriptor) name their `format` (".fbx"); their errors
// call the reader "the Assimp importer".
Result<ImageReply> askImageReader(ImageReaderOp op, const std::string& path,
                                  double timeoutSeconds = 0, PixelCopy copy = PixelCopy::kDirect,
                                  int descriptor = -1, const std::string& format = {});

} // namespace meso
