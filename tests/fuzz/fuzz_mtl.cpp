// OBJ material libraries.
#include <meso/io/mesh/mtl_reader.h>

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    (void)meso::parseMtl({reinterpret_cast<const char*>(data), size}, "/fuzz");
    return 0;
}
