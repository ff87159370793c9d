// The bake job's options: the field table behind its JSON and flags, the checks of its values,
// its output names and its listed groups. Apart from the baker, so that tools which only read
// jobs (the fuzz target for job files) need none of the ray tracing.
#include <meso/jobs/bake_job.h>

#include <meso/core/system_memory.h>
#include <meso/core/text.h>
#include <meso/io/texture/block_texture.h>
#include <meso/io/image/image_io.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace meso {

namespace {

const JobField<BakeJob> kBakeJobFields[] = {
    {"high", &BakeJob::high, "the fine mesh whose detail is baked", {}, true},
    {"low", &BakeJob::low, "the coarse mesh with UVs the maps belong to", {}, true},
    {"output",
     &BakeJob::output,
     "output image (several maps: OUT's name + _<map> per map)",
     {},
     true,
     false,
     "-o"},
    {"map", &BakeJob::map, "maps to bake, several allowed", bakeMapNames()},
    {"pack", &BakeJob::pack,
     "a packed file NAME=R,G,B[,A] of map channels, '1-MAP' and constants (e.g. "
     "orm=ao,roughness,metallic), written as OUT's name + _NAME; several allowed"},
    {"preset", &BakeJob::preset,
     "the files, names, packing, green and colour spaces an engine imports as they are",
     enginePresetNames()},
    {"size", &BakeJob::size, "square target size in texels"},
    {"width", &BakeJob::width, "target width (overrides --size)"},
    {"height", &BakeJob::height, "target height (overrides --size)"},
    {"samples", &BakeJob::samples, "stratified samples per texel (a square: 1, 4, 16, 64)"},
    {"cage", &BakeJob::cage, "cage mesh with the low mesh's topology", {}, true},
    {"extrude", &BakeJob::extrude,
     "reach of the rays outside and inside the low surface, mesh units along its normal (default: "
     "measured from the meshes)"},
    {"max-front", &BakeJob::maxFront,
     "farthest hit outside the low surface, mesh units along its normal at every texel (default: "
     "--extrude, else measured; with --cage: the cage)"},
    {"max-back", &BakeJob::maxBack,
     "farthest hit inside the low surface, mesh units along its normal at every texel (default: "
     "--extrude, else measured; with --cage: the cage's distance)"},
    {"rays",
     &BakeJob::rays,
     "ray directions: auto (straight, averaged at hard edges; --cage: averaged), averaged "
     "(position-averaged normals, gap-free at hard edges), straight (the low's normals, no skew)",
     {"auto", "averaged", "straight"}},
    {"skew-mask",
     &BakeJob::skewMask,
     "greyscale image in the low's UVs that sets the rays texel by texel: 0 averaged, 1 straight",
     {},
     true},
    {"padding", &BakeJob::padding, "texels of padding around islands, or 'full'"},
    {"y", &BakeJob::y, "green channel: +Y (OpenGL) or -Y (DirectX)", {"gl", "dx"}},
    {"bits", &BakeJob::bits, "8 (dithered), 16, or 32 (float, .exr/.tif)"},
    {"format", &BakeJob::format,
     "block format of .dds / .ktx2 outputs (auto: bc5 for tangent normals, bc4 for one "
     "channel, bc7 for colour)",
     withFirstChoice("auto", blockFormatNames())},
    {"bc7-quality",
     &BakeJob::bc7Quality,
     "bc7 encoder effort: fast, default (about 4 dB over mode 6 alone on colour), slow",
     {"default", "fast", "slow"}},
    {"zstd", &BakeJob::zstd, "zstd supercompression level of .ktx2 outputs (1-22; 0: none)"},
    {"bitangent",
     &BakeJob::bitangent,
     "how the renderer rebuilds the bitangent",
     {"per-pixel", "per-vertex"}},
    {"ao-rays", &BakeJob::aoRays, "secondary rays per sample (ao, bent-normal, thickness)"},
    {"ao-distance", &BakeJob::aoDistance,
     "occluders within this distance count, mesh units (default 10% of the high mesh's "
     "diagonal)"},
    {"curvature-scale", &BakeJob::curvatureScale,
     "curvature maps: the radius of curvature that reaches white (convex) or black (concave), "
     "mesh units (default 1% of the high mesh's diagonal)"},
    {"thickness-distance", &BakeJob::thicknessDistance,
     "thickness maps: the depth that is white, mesh units (default 10% of the high mesh's "
     "diagonal)"},
    {"space",
     &BakeJob::space,
     "space of bent-normal maps: tangent (encoded as normal maps) or object",
     {"tangent", "object"}},
    {"gltf",
     &BakeJob::gltf,
     "also write the low mesh (.gltf/.glb) with its tangents and a material of the baked maps "
     "(normal, ao as occlusion, base-color)",
     {},
     true},
    {"allow-misses", &BakeJob::allowMisses, "exit 0 even when every ray misses"},
    {"udim", &BakeJob::udim,
     "bake every UDIM tile the UVs use (1001 + u + 10·v) into its own files: OUT's name + "
     ".<tile>, or <UDIM> in OUT replaced"},
    {"match",
     &BakeJob::match,
     "bake groups: 'name' lets a low part's rays hit only the high parts of its base name "
     "(suffix _low/_high/_lo/_hi removed, any case)",
     {"none", "name"}},
    {"groups", &BakeJob::groups,
     "explicit bake groups, a JSON file or text: [{\"name\": N, \"low\": [parts], "
     "\"high\": [parts], \"extrude\" / \"max-front\" / \"max-back\": D}, ...]"},
    {"ignore-backfaces", &BakeJob::ignoreBackfaces,
     "rays pass through high triangles whose front faces away from them (floating detail)"},
    {"ignore-high-normal-textures", &BakeJob::ignoreHighNormalTextures,
     "normal, object-normal and bent-normal maps leave out the normal textures of the high "
     "mesh's materials (which they include by default)"},
    {"memory-limit", &BakeJob::memoryLimit,
     "most memory the bake may take, e.g. 8G or 800M (default: what the machine has "
     "available); a bake estimated above it stops before reading the meshes (exit 5)"},
};

BakeMap parseMap(const std::string& name) { return parseBakeMap(name).value_or(BakeMap::kNormal); }

// The listed maps, each once.
std::vector<BakeMap> listedMaps(const BakeJob& job) {
    std::vector<BakeMap> maps;
    for (const std::string& m : job.map) {
        const BakeMap map = parseMap(m);
        if (std::find(maps.begin(), maps.end(), map) == maps.end()) maps.push_back(map);
    }
    return maps;
}

// A preset file's content: one map as baked, or a pack.
BakeFile presetFile(const EngineFile& file) {
    BakeFile out;
    if (const std::optional<BakeMap> map = parseBakeMap(file.channels))
        out.map = map;
    else if (Result<PackSpec> pack = parsePackSpec(fmt::format("p={}", file.channels))) {
        out.pack = std::move(*pack);
        out.pack.name = std::string(file.suffix).substr(file.suffix[0] == '_' ? 1 : 0);
    }
    return out;
}

// The job's explicit groups. Errors (usage, naming `source`): an entry that is not an object
// with "low" and "high" lists of part names, an unknown key, a distance that is not a number.
Result<std::vector<BakeGroupSpec>> groupSpecsOfJson(const nlohmann::json& groups,
                                                    const std::string& source) {
    std::vector<BakeGroupSpec> specs;
    for (size_t i = 0; i < groups.size(); ++i) {
        const nlohmann::json& g = groups[i];
        const std::string where = fmt::format("bake group {}", i + 1);
        if (!g.is_object()) return usageError(source, where + " is not a JSON object");
        BakeGroupSpec spec;
        spec.name = fmt::format("group {}", i + 1);
        for (const auto& [key, value] : g.items()) {
            if (key == "name" && value.is_string())
                spec.name = value.get<std::string>();
            else if (key == "low" || key == "high") {
                std::vector<std::string>& parts = key == "low" ? spec.lowParts : spec.highParts;
                for (const nlohmann::json& part :
                     value.is_array() ? value : nlohmann::json{value}) {
                    if (!part.is_string())
                        return usageError(source, where + ": \"" + key + "\" lists part names");
                    parts.push_back(part.get<std::string>());
                }
            } else if (key == "extrude" || key == "max-front" || key == "max-back") {
                if (!value.is_number() || value.get<double>() < 0)
                    return usageError(source, where + ": \"" + key + "\" takes a distance >= 0");
                (key == "extrude"     ? spec.extrude
                 : key == "max-front" ? spec.maxFront
                                      : spec.maxBack) = value.get<float>();
            } else
                return usageError(source,
                                  fmt::format("{}: unknown key '{}' (name, low, high, extrude, "
                                              "max-front, max-back)",
                                              where, key));
        }
        if (spec.lowParts.empty() || spec.highParts.empty())
            return usageError(source,
                              where + " ('" + spec.name + "') needs \"low\" and \"high\" parts");
        specs.push_back(std::move(spec));
    }
    return specs;
}

} // namespace

bool blockFormatHoldsMap(BlockFormat format, BakeMap map, const std::string& space) {
    // bc5 keeps x and y and rebuilds z (block_texture.h): only unit tangent-space normals.
    if (format != BlockFormat::kBc5) return true;
    return map == BakeMap::kNormal || (map == BakeMap::kBentNormal && space == "tangent");
}

bool isFloatImageExtension(const std::string& path) {
    const std::string ext = lowerExtension(path);
    return ext == ".exr" || ext == ".tif" || ext == ".tiff";
}

std::vector<BakeMap> bakeJobMaps(const BakeJob& job) {
    std::vector<BakeMap> maps = listedMaps(job);
    const auto add = [&](BakeMap m) {
        if (std::find(maps.begin(), maps.end(), m) == maps.end()) maps.push_back(m);
    };
    for (const BakeFile& f : bakeJobFiles(job)) {
        if (f.map) add(*f.map);
        for (const PackChannel& c : f.pack.channels)
            if (c.map) add(*c.map);
    }
    return maps;
}

std::string bakeTilePath(const std::string& path, int tile) {
    if (tile < 0) return path;
    std::filesystem::path p(path);
    std::string stem = p.stem().string();
    const std::string name = std::to_string(tile);
    if (const size_t token = stem.find("<UDIM>"); token != std::string::npos)
        stem.replace(token, 6, name);
    else
        stem += "." + name;
    return (p.parent_path() / (stem + p.extension().string())).string();
}

std::string bakeJobGreen(const BakeJob& job) {
    const EnginePreset* preset = findEnginePreset(job.preset);
    return preset ? preset->green : job.y;
}

std::string bakeJobGltfPath(const BakeJob& job) {
    if (!job.gltf.empty()) return job.gltf;
    const EnginePreset* preset = findEnginePreset(job.preset);
    if (!preset || !preset->gltf || job.output.empty()) return {};
    const std::filesystem::path p(job.output);
    return (p.parent_path() / (p.stem().string() + ".gltf")).string();
}

std::vector<BakeFile> bakeJobFiles(const BakeJob& job) {
    const std::filesystem::path p(job.output);
    const std::string stem = p.stem().string(), ext = p.extension().string();
    const auto named = [&](const std::string& name, const std::string& extension) {
        return (p.parent_path() / (name + extension)).string();
    };
    std::vector<BakeFile> files;
    const EnginePreset* preset = findEnginePreset(job.preset);
    if (preset)
        for (const EngineFile& f : preset->files) {
            BakeFile file = presetFile(f);
            file.path = named(preset->prefix + stem + f.suffix, ext);
            files.push_back(std::move(file));
        }
    const std::vector<BakeMap> listed = listedMaps(job);
    std::vector<BakeMap> own; // listed maps the preset does not write already
    for (BakeMap m : listed)
        if (std::none_of(files.begin(), files.end(), [&](const BakeFile& f) { return f.map == m; }))
            own.push_back(m);
    std::vector<PackSpec> packs;
    for (const std::string& text : job.pack)
        if (Result<PackSpec> pack = parsePackSpec(text)) packs.push_back(std::move(*pack));
    const bool single = !preset && packs.empty() && own.size() == 1;
    for (BakeMap m : own) {
        BakeFile file;
        file.map = m;
        const std::string mapExt =
            m == BakeMap::kDisplacement && !isFloatImageExtension(job.output) ? ".exr" : ext;
        file.path = single ? job.output : named(stem + "_" + toString(m), mapExt);
        files.push_back(std::move(file));
    }
    for (PackSpec& pack : packs) {
        BakeFile file;
        file.path = named(stem + "_" + pack.name, ext);
        file.pack = std::move(pack);
        files.push_back(std::move(file));
    }
    return files;
}

Result<std::vector<BakeGroupSpec>> bakeGroupSpecs(const BakeJob& job, const std::string& source) {
    if (!job.groups.is_array()) return usageError(source, "--groups takes a list of groups");
    return groupSpecsOfJson(job.groups, source);
}

JobFields<BakeJob> bakeJobFields() { return kBakeJobFields; }

std::vector<std::string> bakeMapNames() {
    std::vector<std::string> names;
    for (const BakeMapRow& row : bakeMapTable()) names.push_back(row.name);
    return names;
}

std::string bakeOutputPath(const BakeJob& job, BakeMap map, int udimTile) {
    for (const BakeFile& f : bakeJobFiles(job))
        if (f.map == map) return bakeTilePath(f.path, udimTile);
    // Baked for packs only: the name a listed map would have.
    const std::filesystem::path p(job.output);
    return bakeTilePath(
        (p.parent_path() / (p.stem().string() + "_" + toString(map) + p.extension().string()))
            .string(),
        udimTile);
}

Status validateBakeJob(const BakeJob& job, const std::string& source) {
    if (Status s = checkJobChoices(job, bakeJobFields(), source); !s) return s;
    const std::pair<const char*, const std::string*> required[] = {
        {"high", &job.high}, {"low", &job.low}, {"output", &job.output}};
    for (const auto& [key, value] : required)
        if (value->empty())
            return usageError(source,
                              fmt::format("the bake needs --{} (or \"{}\" in the job)", key, key));
    const int width = job.width > 0 ? job.width : job.size;
    const int height = job.height > 0 ? job.height : job.size;
    if (width > kMaxImageSide || height > kMaxImageSide || width <= 0 || height <= 0)
        return usageError(source,
                          fmt::format("the target size {} x {} is outside 1 .. {} texels per side",
                                      width, height, kMaxImageSide));
    const int grid = int(std::lround(std::sqrt(double(job.samples))));
    if (job.samples < 1 || grid * grid != job.samples)
        return usageError(source,
                          fmt::format("--samples {} is not a square number (use 1, 4, 9, 16, 25, "
                                      "36, 49 or 64)",
                                      job.samples));
    if (!job.memoryLimit.empty() && !parseByteSize(job.memoryLimit))
        return usageError(source,
                          "--memory-limit takes a size such as 8G, 800M or a byte count, not '" +
                              job.memoryLimit + "'");
    if (job.padding != "full") {
        size_t used = 0;
        int texels = -1;
        try {
            texels = std::stoi(job.padding, &used);
        } catch (const std::exception&) {
        }
        if (texels < 0 || used != job.padding.size())
            return usageError(source,
                              "--padding takes a texel count or 'full', not '" + job.padding + "'");
    }
    if (job.bits != 8 && job.bits != 16 && job.bits != 32)
        return usageError(source, fmt::format("--bits {} is not 8, 16 or 32", job.bits));
    if (!job.groups.is_array()) return usageError(source, "--groups takes a list of groups");
    if (!job.groups.empty() && job.match == "name")
        return usageError(source, "--groups lists the bake groups itself: leave out --match name");
    if (Result<std::vector<BakeGroupSpec>> specs = bakeGroupSpecs(job, source); !specs)
        return specs.error();
    if (job.aoRays < 0) return usageError(source, "--ao-rays must not be negative");
    for (const std::string& text : job.pack)
        if (Result<PackSpec> pack = parsePackSpec(text, source); !pack) return pack.error();
    const EnginePreset* preset = findEnginePreset(job.preset);
    if (job.map.empty() && job.pack.empty() && !preset)
        return usageError(source, "the bake needs at least one --map, --pack or --preset");
    if (preset && job.y == "dx" && std::string(preset->green) == "gl")
        return usageError(source,
                          fmt::format("--y dx conflicts with --preset {}, whose engine imports "
                                      "OpenGL (+Y) normal maps: leave out --y",
                                      job.preset));
    const std::vector<BakeFile> files = bakeJobFiles(job);
    for (size_t i = 0; i < files.size(); ++i)
        for (size_t j = 0; j < i; ++j)
            if (files[i].path == files[j].path)
                return usageError(source,
                                  fmt::format("two of the bake's files would be '{}': give the "
                                              "packs other names",
                                              files[i].path));
    const std::vector<BakeMap> maps = bakeJobMaps(job);
    if (job.format != "auto" && !isBlockTextureExtension(job.output))
        return usageError(source, "--format " + job.format + " needs a .dds or .ktx2 output");
    if (job.zstd < 0 || job.zstd > 22)
        return usageError(source, "--zstd takes a level from 1 to 22 (0: none)");
    if (job.zstd > 0 && lowerExtension(job.output) != ".ktx2")
        return usageError(source, "--zstd needs a .ktx2 output");
    // Found before any mesh is read or ray cast, so a bake never stops half-written on them.
    for (const BakeFile& f : files) {
        const int channels = f.map ? channelCount(*f.map) : int(f.pack.channels.size());
        const std::string what =
            f.map ? fmt::format("the {} map", toString(*f.map)) : "the packed file " + f.path;
        if (lowerExtension(f.path) == ".hdr" && channels != 3)
            return usageError(source,
                              fmt::format("Radiance HDR holds three channels and {} has {}: name "
                                          "another output format (.exr holds any)",
                                          what, channels));
        if (!f.map && job.format == "bc5")
            return usageError(source,
                              fmt::format("--format bc5 cannot hold {} (bc5 holds tangent-space "
                                          "normal maps only): use --format bc7 or auto",
                                          what));
    }
    if (job.format != "auto")
        for (BakeMap m : listedMaps(job))
            if (!blockFormatHoldsMap(*parseBlockFormat(job.format), m, job.space))
                return usageError(source,
                                  fmt::format("--format {} cannot hold the {} map ({} holds "
                                              "tangent-space normal maps only): bake it in "
                                              "another run, or use --format bc7 or auto",
                                              job.format, toString(m), job.format));
    if (job.bits == 32 && !isFloatImageExtension(job.output))
        return usageError(source, "--bits 32 writes floats: name an .exr or .tif output");
    if (files.size() == 1 && files[0].map == BakeMap::kDisplacement &&
        !isFloatImageExtension(job.output))
        return usageError(
            source, "a displacement map holds mesh units as floats: name an .exr or .tif output");
    if (!bakeJobGltfPath(job).empty()) {
        if (std::none_of(files.begin(), files.end(),
                         [](const BakeFile& f) { return f.map == BakeMap::kNormal; }))
            return usageError(source, "--gltf binds the normal map: add --map normal");
        if (lowerExtension(bakeOutputPath(job, BakeMap::kNormal)) != ".png" || job.bits == 32)
            return usageError(source, "--gltf needs the maps as 8- or 16-bit .png files");
        if (job.udim)
            return usageError(source,
                              "--gltf binds one normal map, and glTF has no UDIM tiles: leave "
                              "out --udim or --gltf");
    }
    return {};
}

} // namespace meso
