// PLY, ascii and binary in both byte orders.
#include <meso/io/mesh/ply_reader.h>

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    (void)meso::parsePly({reinterpret_cast<const char*>(data), size}, "fuzz.ply");
    return 0;
}
