// The formats Assimp reads for meso (FBX, DAE, 3DS, OFF, X, ...), through the isolation meso
// uses: the first byte picks the extension, the rest is the file. Assimp may crash or hang in
// its child; what this target checks is that meso itself never does. Each run forks, so it is
// slow: tens of runs a second.
// With MESO_FUZZ_IN_PROCESS set (tests/fuzz/run.sh assimp-inprocess), Assimp and meso's
// conversion of its scene run in this process, with no fork: thousands of runs a second, under
// libFuzzer's -fork=1, which starts a new fuzzing process after each crash or hang. Those are
// then Assimp's crashes (or meso's, which run.sh tells apart by the crash's stack).
#include <meso/io/mesh/assimp_backend.h>
#include <meso/io/mesh/assimp_reader.h>
#include "forked_reader.h"

#include <sanitizer/common_interface_defs.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

// The module's source is linked into this program (tests/fuzz/CMakeLists.txt); this reference
// keeps it, and assimp_reader.cpp then reads through it without loading meso_assimp.so.
extern "C" const meso::AssimpBackend* meso_assimp_backend();
static const meso::AssimpBackend* const kLinkedBackend = meso_assimp_backend();
static const bool kInProcess = std::getenv("MESO_FUZZ_IN_PROCESS") != nullptr;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const char* kExtensions[] = {".fbx", ".dae", ".3ds",  ".off",
                                        ".x",   ".ase", ".ms3d", ".lwo"};
    if (size < 1) return 0;
    const std::string path = "meso-fuzz-" + std::to_string(getpid()) +
                             kExtensions[data[0] % (sizeof kExtensions / sizeof *kExtensions)];
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
    // The child is a copy of the fuzzer: without this, a crash inside Assimp would be reported
    // (and saved) as the fuzzer's own, although meso survives it as an Error.
    const auto quietChild = [](const std::string& p) {
        __sanitizer_set_death_callback(nullptr);
        return meso::readMeshAssimp(p);
    };
    if (kInProcess)
        (void)meso::readMeshAssimp(path);
    else
        (void)meso::readMeshInChild(path, quietChild, "the Assimp importer", 5.0);
    std::remove(path.c_str());
    return 0;
}
