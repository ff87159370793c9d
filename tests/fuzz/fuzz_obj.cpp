// OBJ text (with its statements for parts, materials and vertex colours) into a Mesh.
#include <meso/io/mesh/obj_reader.h>

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // Chunks of 64 bytes: the merge of chunks (relative indices, statements and errors that
    // cross chunk borders) is fuzzed as well as the lines.
    meso::ObjParseOptions options;
    options.readMaterialLibraries = false;
    options.chunkBytes = 64;
    (void)meso::parseObj({reinterpret_cast<const char*>(data), size}, "fuzz.obj", options);
    return 0;
}
