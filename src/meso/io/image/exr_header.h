// OpenEXR headers, walked by meso before OpenEXR reads them. OpenEXR sizes its buffers from what
// a header states (an attribute's byte count, the data window, the number of chunks) before it
// reads the data those numbers describe: a 1 kB file can make it allocate and zero gigabytes.
// Here every such number is checked against the file's size and meso's image caps first.
#pragma once

#include <meso/core/result.h>

#include <cstdint>
#include <span>
#include <string>

namespace meso {

// True if `bytes` start with OpenEXR's magic number.
bool hasExrSignature(std::span<const uint8_t> bytes);

// An input error naming `path` if an OpenEXR file's headers (every part's) are cut short, hold
// an attribute that runs past the end of the file, a data window that is empty or wider or
// taller than kMaxImageSide (image_io.h), a negative chunk count, or more chunks than the file
// has room for their 8-byte offsets after the headers. Bytes that are not OpenEXR pass.
Status checkExrHeader(std::span<const uint8_t> bytes, const std::string& path);

// checkExrHeader of the file at `path` (which passes if it cannot be read: the reader says why).
Status checkExrHeaderFile(const std::string& path);

} // namespace meso
