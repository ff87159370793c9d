// What a bake writes: a file per map it lists, packed files (channels of several maps in one
// image, as engines import them: `--pack NAME=R,G,B[,A]`), and engine presets that name both
// with the engine's file names, green convention and colour spaces (`--preset`).
#pragma once

#include <meso/bake/bake_maps.h>
#include <meso/core/image.h>
#include <meso/core/result.h>
#include <meso/maps/normal_map_detect.h>

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace meso {

// One channel of a packed file: channel `channel` of a map (1 - it where `inverted`), or a
// constant where `map` is empty.
struct PackChannel {
    std::optional<BakeMap> map;
    int channel = 0;
    bool inverted = false;
    float constant = 0;
};

// A packed file: its name (the file is OUT's stem + "_" + name, or a preset's name) and its 1 to
// 4 channels (R, G, B, A).
struct PackSpec {
    std::string name;
    std::vector<PackChannel> channels;
    // Written sRGB-encoded: its first three channels are one colour map's R, G, B (base-color
    // with opacity in alpha, say). Every other packed file is linear data.
    bool srgb = false;
};

// Parses "NAME=C1,C2,C3[,C4]" (a single channel is also allowed). A channel is a one-channel
// map ("roughness"), a channel of a three-channel map ("base-color.r", "normal.y"; r g b or
// x y z), either one after "1-" ("1-roughness": smoothness), or a number in [0, 1]. Errors
// (usage, naming `source`): no "=", a name that is empty or not a file-name word, no channel or
// more than four, an unknown map, a channel a map does not have, a three-channel map without
// its channel, a number outside [0, 1].
Result<PackSpec> parsePackSpec(std::string_view text, const std::string& source = {});
// The channel as parsePackSpec reads it ("1-roughness", "base-color.r", "0.5").
std::string toString(const PackChannel& channel);

// One file of an engine preset.
struct EngineFile {
    const char* suffix;   // the file is prefix + OUT's stem + suffix + OUT's extension
    const char* channels; // a map name, or packed channels as --pack takes them
};

// What an engine imports as it is (docs/USAGE.md, "Engine presets", gives each one's source).
struct EnginePreset {
    const char* name;      // as --preset takes it
    const char* prefix;    // before OUT's stem ("T_" for Unreal)
    GreenConvention green; // of the normal maps the engine imports
    std::vector<EngineFile> files;
    bool gltf;          // also writes OUT's stem + ".gltf" with the material bound
    const char* source; // the engine's documentation the conventions come from
};
std::span<const EnginePreset> enginePresets();
const EnginePreset* findEnginePreset(std::string_view name);
std::vector<std::string> enginePresetNames(); // "none" first
// The presets as Markdown, a row per file (preset, file, channels, colour space, green): what
// `meso bake --list-maps` prints after the maps and docs/USAGE.md holds.
std::string enginePresetsMarkdown();

// The image of a packed file: each channel from the maps `mapImage` gives (padded, as the
// bake holds them, width × height each), clamped to [0, 1].
Image composePackedImage(const PackSpec& pack, int width, int height,
                         const std::function<const Image&(BakeMap)>& mapImage);

} // namespace meso
