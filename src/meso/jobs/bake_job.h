// A whole bake as one library call: everything `meso bake` does, for every front end (the
// command line, batch manifests, the Python module). runBakeJob reads the meshes, builds
// MikkTSpace tangents, the cage and the ray scene, bakes every UDIM tile asked for, gives the
// height maps of all tiles one range, pads, encodes (8-bit dithered, 16, 32), writes metadata,
// and commits the files only once every one of them is written.
//
// A BakeJob reads and writes JSON with the keys of `meso bake`'s long flags (bakeJobFields),
// so a bake saved as a preset replays byte for byte: `meso bake --job preset.json`.
#pragma once

#include <meso/bake/bake_groups.h>
#include <meso/bake/bake_outputs.h>
#include <meso/jobs/bake_memory.h>
#include <meso/bake/baker.h>
#include <meso/bake/ray_directions.h>
#include <meso/core/image.h>
#include <meso/core/job_fields.h>
#include <meso/core/result.h>
#include <meso/core/system_memory.h>
#include <meso/jobs/option_kinds.h>
#include <meso/maps/block_compression.h>
#include <meso/maps/normal_map_detect.h>
#include <meso/tangent/frame.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace meso {

struct BakeJob {
    std::string high, low, output, cage, gltf;
    std::vector<BakeMap> maps{BakeMap::kNormal}; // --map
    // Packed files (bake_outputs.h; "NAME=R,G,B[,A]" on the command line): their maps are
    // baked too.
    std::vector<PackSpec> packs; // --pack
    // An engine's files and conventions (bake_outputs.h), or null. With a preset, --map and
    // --pack add files beside the preset's; a listed map the preset writes is written once.
    const EnginePreset* preset = nullptr;
    int size = 1024, width = 0, height = 0; // width / height 0: size
    int samples = 1;                        // a perfect square
    // Reach of the rays, depths along the low surface's normal (ray_directions.h): front
    // outside, back inside. maxFront / maxBack < 0: `extrude`; extrude < 0 as well: measured
    // from the meshes (cage_distances.h), per bake group where there are groups. With a cage
    // mesh: the cage's depth.
    float extrude = -1;
    float maxFront = -1, maxBack = -1;
    RayMode rays = RayMode::kAuto; // ray directions (ray_directions.h)
    std::string skewMask;          // greyscale image in the low's UVs (0 averaged, 1 straight)
    int padding = 16;              // texels, or kPadFull (bake/padding.h; "full")
    GreenConvention y = GreenConvention::kOpenGl; // of normal maps (a preset's wins)
    int bits = 8;                                 // 8 (dithered), 16, 32 (float: .exr / .tif)
    std::optional<BlockFormat> format;            // of .dds / .ktx2 outputs; none: by map kind
    Bc7Quality bc7Quality = Bc7Quality::kDefault;
    int zstd = 0; // .ktx2 outputs: zstd supercompression level, 0 none
    BitangentMode bitangent = BitangentMode::kPerPixel;
    int aoRays = 16;
    float aoDistance = -1;               // < 0: 10% of the high mesh's diagonal
    float curvatureScale = -1;           // < 0: 1% of the high mesh's diagonal
    float thicknessDistance = -1;        // < 0: 10% of the high mesh's diagonal
    MapSpace space = MapSpace::kTangent; // of bent-normal maps
    bool allowMisses = false;
    bool udim = false;
    bool ignoreBackfaces = false; // primary rays pass through high triangles seen from behind
    // Normal, object-normal and bent-normal maps leave out the high materials' normal textures.
    bool ignoreHighNormalTextures = false;
    // The most memory the bake may take, in bytes ("12G", "800M" on the command line); none:
    // what the machine has available (bake_memory.h). A bake whose estimate exceeds it stops
    // before reading a mesh.
    std::optional<uint64_t> memoryLimit;
    BakeMatch match = BakeMatch::kNone; // none: every low part hits every high part
    // Explicit bake groups (Marmoset's): a list of {"name", "low": [parts], "high": [parts]}
    // with optional "extrude", "max-front", "max-back" of the group's own; empty: none.
    nlohmann::json groups = nlohmann::json::array();
};

// The table behind the JSON form and the command line's flags.
JobFields<BakeJob> bakeJobFields();

struct BakedImage {
    BakeMap map;
    int udimTile;     // -1: the [0, 1]² atlas
    std::string path; // empty for a map baked only for packs
    Image image;      // as written before quantization: padded, green flipped for dx
    std::string pack; // a packed file's name (its channels in `image`; `map` unused), or empty
};

// The reach a bake used: the job's, or measured from the meshes.
struct BakeReach {
    std::string group;                             // empty: the whole bake
    float frontMeshUnits = -1, backMeshUnits = -1; // < 0: the cage mesh's depth
    bool measured = false;                         // either one measured from the meshes
};

struct BakeJobResult {
    BakeStats stats;
    std::vector<BakeReach> reach;                         // one for the bake, or one per bake group
    std::vector<int> udimTiles;                           // empty unless the job set udim
    float heightMinMeshUnits = 0, heightMaxMeshUnits = 0; // the range height maps share
    std::vector<std::string> outputs;                     // every file written
    std::vector<BakedImage> images;  // filled when RunBakeOptions::keepImages is set
    nlohmann::json summary;          // what `meso bake --json` prints
    uint64_t estimatedPeakBytes = 0; // estimateBakeJobMemory's, stated before the bake ran
};

struct RunBakeOptions {
    bool writeFiles = true;  // false: bake in memory only (keepImages gives the maps)
    bool keepImages = false; // return each map's float image in BakeJobResult::images
    std::function<void(const std::string&)> warning; // each warning, one line; may be empty
    // Called once the totals are known, also when the bake is then refused (every ray missed).
    std::function<void(const nlohmann::json&)> summary;
};

// The maps the job bakes, each once: those it lists, then those its packs and preset read, in
// the order first named.
std::vector<BakeMap> bakeJobMaps(const BakeJob& job);

// A file the job writes: one map as baked (`map`), or a packed file (`pack`).
struct BakeFile {
    std::string path; // of the [0, 1]² atlas; bakeTilePath gives a UDIM tile's
    std::optional<BakeMap> map;
    PackSpec pack;
};
// Every image file of the job, in order: the preset's, the listed maps', the packs'. Names:
// `output` itself for a job of one map file; else the preset's (prefix + stem + suffix), stem
// + "_<map>" per listed map (displacement in .exr where the output's format holds no floats),
// stem + "_<name>" per pack. Packs that do not parse are left out (validateBakeJob reports them).
std::vector<BakeFile> bakeJobFiles(const BakeJob& job);
// `path` of UDIM tile `tile`: "<UDIM>" in the name replaced, or ".<tile>" before the extension.
std::string bakeTilePath(const std::string& path, int tile);
// The green convention normal maps are written in: the preset's, else --y.
GreenConvention bakeJobGreen(const BakeJob& job);
// The glTF file the job writes: --gltf, else OUT's stem + ".gltf" for a preset that writes one,
// else empty.
std::string bakeJobGltfPath(const BakeJob& job);
// The job's listed groups (BakeJob::groups). Errors (usage, naming `source`): an entry that is
// not an object with "low" and "high" part names, an unknown key, a distance that is not a
// number >= 0.
Result<std::vector<BakeGroupSpec>> bakeGroupSpecs(const BakeJob& job,
                                                  const std::string& source = {});
// True if a .dds / .ktx2 file of `format` can hold `map` (of bent-normal maps in `space`):
// bc5 holds tangent-space normal maps only, the other formats any map.
bool blockFormatHoldsMap(BlockFormat format, BakeMap map, MapSpace space);
// .exr, .tif and .tiff hold floats.
bool isFloatImageExtension(const std::string& path);

// Checks the job's values without touching any file (usage errors naming `source`).
Status validateBakeJob(const BakeJob& job, const std::string& source = {});

// The job's estimated peak memory from its meshes' headers (bake_memory.h), and what it is
// held against: --memory-limit, else the memory available now. Errors: a mesh's header cannot
// be read (input).
struct BakeJobMemory {
    BakeMemoryInputs inputs;
    BakeMemoryEstimate estimate;
    std::optional<MemoryLimit> limit;
};
Result<BakeJobMemory> estimateBakeJobMemory(const BakeJob& job);

// Runs the bake. Errors: usage (bad values), input (unreadable meshes, no UVs, no texel covered),
// output (cannot write, or would overwrite an input), failure (every ray missed, unless
// allowMisses), missing feature (the memory estimate exceeds the limit: one line naming both and
// what would fit, before any mesh is read; where a mesh's header cannot be read there is no
// estimate, and its reader's error follows). Nothing is written unless the whole bake succeeds.
Result<BakeJobResult> runBakeJob(const BakeJob& job, const RunBakeOptions& options = {});

// The file a map of the job goes to (bakeJobFiles' name for it; a map baked only for packs gets
// the name a listed one would have); a UDIM tile as bakeTilePath says (low.1001.png).
std::string bakeOutputPath(const BakeJob& job, BakeMap map, int udimTile = -1);

} // namespace meso
