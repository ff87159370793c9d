// STL, ascii and binary.
#include <meso/io/mesh/stl_reader.h>

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    (void)meso::parseStl({reinterpret_cast<const char*>(data), size}, "fuzz.stl");
    return 0;
}
