// glTF JSON and GLB (told apart by the "glTF" magic), no external files.
#include <meso/io/mesh/gltf_reader.h>

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    (void)meso::parseGltf({reinterpret_cast<const char*>(data), size}, "fuzz.gltf", false);
    return 0;
}
