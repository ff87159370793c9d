// What meso says when a parser it runs in its reader process (image_reader_process.h: image
// codecs and Assimp) crashes or hangs: one input Error naming the file and the reader.
#pragma once

#include <meso/core/result.h>

#include <string>

namespace meso {

// What a reader is allowed for a file: a minute plus two seconds per MB of it.
double defaultReaderTimeout(const std::string& path);
// The errors for a reader that ended by a signal (a waitpid status) or did not finish in time;
// `reader` names it ("the image reader", "the Assimp importer").
Error readerCrashError(const std::string& path, const std::string& reader, int status);
Error readerTimeoutError(const std::string& path, const std::string& reader, double seconds);

} // namespace meso
