// Render-scene files (meso render --scene): JSON text into a SceneDescription, nothing loaded.
#include <meso/render/scene.h>

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    (void)meso::render::parseSceneJson({reinterpret_cast<const char*>(data), size},
                                       "/fuzz/scene.json");
    return 0;
}
