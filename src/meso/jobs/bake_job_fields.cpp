// The bake job's options: the field table behind its JSON and flags, the checks of its values,
// its output names and its listed groups. Apart from the baker, so that tools which only read
// jobs (the fuzz target for job files) need none of the ray tracing.
#include <meso/jobs/bake_job.h>

#include <meso/bake/padding.h>
#include <meso/jobs/option_names.h>
#include <meso/core/system_memory.h>
#include <meso/core/text.h>
#include <meso/io/texture/block_texture.h>
#include <meso/io/image/image_io.h>

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

namespace meso {

namespace {

// --padding: a texel count, or "full" (kPadFull).
Result<int> parsePadding(const std::string& text) {
    if (text == "full") return kPadFull;
    int texels = -1;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), texels);
    if (ec != std::errc() || end != text.data() + text.size() || texels < 0)
        return usageError("--padding takes a texel count or 'full', not '" + text + "'");
    return texels;
}

std::string formatPadding(int texels) {
    return texels == kPadFull ? "full" : std::to_string(texels);
}

// --memory-limit: a size such as 8G, 800M or a byte count; "" for none.
Result<std::optional<uint64_t>> parseMemoryLimit(const std::string& text) {
    if (text.empty()) return std::optional<uint64_t>();
    if (const std::optional<uint64_t> bytes = parseByteSize(text)) return bytes;
    return usageError("--memory-limit takes a size such as 8G, 800M or a byte count, not '" + text +
                      "'");
}

// In the largest binary unit that divides it, as parseByteSize reads it back.
std::string formatMemoryLimit(const std::optional<uint64_t>& bytes) {
    if (!bytes) return {};
    for (const auto& [unit, size] : {std::pair{"T", 1ull << 40}, std::pair{"G", 1ull << 30},
                                     std::pair{"M", 1ull << 20}, std::pair{"K", 1ull << 10}})
        if (*bytes % size == 0) return std::to_string(*bytes / size) + unit;
    return std::to_string(*bytes);
}

Result<PackSpec> parsePack(const std::string& text) { return parsePackSpec(text); }

// NAME=C1,C2,... as parsePackSpec reads it.
std::string formatPack(const PackSpec& pack) {
    std::string text = pack.name + "=";
    for (size_t i = 0; i < pack.channels.size(); ++i)
        text += (i ? "," : "") + toString(pack.channels[i]);
    return text;
}

const JobField<BakeJob> kBakeJobFields[] = {
    {"high", &BakeJob::high, "the fine mesh whose detail is baked", true},
    {"low", &BakeJob::low, "the coarse mesh with UVs the maps belong to", true},
    {"output", &BakeJob::output, "output image (several maps: OUT's name + _<map> per map)", true,
     false, "-o"},
    {"map", choiceListField(&BakeJob::maps, bakeMapChoices()), "maps to bake, several allowed"},
    {"pack", textListField(&BakeJob::packs, parsePack, formatPack),
     "a packed file NAME=R,G,B[,A] of map channels, '1-MAP' and constants (e.g. "
     "orm=ao,roughness,metallic), written as OUT's name + _NAME; several allowed"},
    {"preset", choiceField(&BakeJob::preset, presetChoices()),
     "the files, names, packing, green and colour spaces an engine imports as they are"},
    {"size", &BakeJob::size, "square target size in texels"},
    {"width", &BakeJob::width, "target width (overrides --size)"},
    {"height", &BakeJob::height, "target height (overrides --size)"},
    {"samples", &BakeJob::samples, "stratified samples per texel (a square: 1, 4, 16, 64)"},
    {"cage", &BakeJob::cage, "cage mesh with the low mesh's topology", true},
    {"extrude", &BakeJob::extrude,
     "reach of the rays outside and inside the low surface, mesh units along its normal (default: "
     "measured from the meshes)"},
    {"max-front", &BakeJob::maxFront,
     "farthest hit outside the low surface, mesh units along its normal at every texel (default: "
     "--extrude, else measured; with --cage: the cage)"},
    {"max-back", &BakeJob::maxBack,
     "farthest hit inside the low surface, mesh units along its normal at every texel (default: "
     "--extrude, else measured; with --cage: the cage's distance)"},
    {"rays", choiceField(&BakeJob::rays, rayModeNames()),
     "ray directions: auto (straight, averaged at hard edges; --cage: averaged), averaged "
     "(position-averaged normals, gap-free at hard edges), straight (the low's normals, no "
     "skew)"},
    {"skew-mask", &BakeJob::skewMask,
     "greyscale image in the low's UVs that sets the rays texel by texel: 0 averaged, 1 straight",
     true},
    {"padding", textField(&BakeJob::padding, parsePadding, formatPadding),
     "texels of padding around islands, or 'full'"},
    {"y", choiceField(&BakeJob::y, greenNames()), "green channel: +Y (OpenGL) or -Y (DirectX)"},
    {"bits", &BakeJob::bits, "8 (dithered), 16, or 32 (float, .exr/.tif)"},
    {"format", choiceField(&BakeJob::format, withNone("auto", blockFormatChoices())),
     "block format of .dds / .ktx2 outputs (auto: bc5 for tangent normals, bc4 for one "
     "channel, bc7 for colour)"},
    {"bc7-quality", choiceField(&BakeJob::bc7Quality, bc7QualityNames()),
     "bc7 encoder effort: fast, default (about 4 dB over mode 6 alone on colour), slow"},
    {"zstd", &BakeJob::zstd, "zstd supercompression level of .ktx2 outputs (1-22; 0: none)"},
    {"bitangent", choiceField(&BakeJob::bitangent, bitangentNames()),
     "how the renderer rebuilds the bitangent"},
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
    {"space", choiceField(&BakeJob::space, mapSpaceNames()),
     "space of bent-normal maps: tangent (encoded as normal maps) or object"},
    {"gltf", &BakeJob::gltf,
     "also write the low mesh (.gltf/.glb) with its tangents and a material of the baked maps "
     "(normal, ao as occlusion, base-color)",
     true},
    {"allow-misses", &BakeJob::allowMisses, "exit 0 even when every ray misses"},
    {"udim", &BakeJob::udim,
     "bake every UDIM tile the UVs use (1001 + u + 10·v) into its own files: OUT's name + "
     ".<tile>, or <UDIM> in OUT replaced"},
    {"match", choiceField(&BakeJob::match, bakeMatchNames()),
     "bake groups: 'name' lets a low part's rays hit only the high parts of its base name "
     "(suffix _low/_high/_lo/_hi removed, any case)"},
    {"groups", &BakeJob::groups,
     "explicit bake groups, a JSON file or text: [{\"name\": N, \"low\": [parts], "
     "\"high\": [parts], \"extrude\" / \"max-front\" / \"max-back\": D}, ...]"},
    {"ignore-backfaces", &BakeJob::ignoreBackfaces,
     "rays pass through high triangles whose front faces away from them (floating detail)"},
    {"ignore-high-normal-textures", &BakeJob::ignoreHighNormalTextures,
     "normal, object-normal and bent-normal maps leave out the normal textures of the high "
     "mesh's materials (which they include by default)"},
    {"memory-limit", textField(&BakeJob::memoryLimit, parseMemoryLimit, formatMemoryLimit),
     "most memory the bake may take, e.g. 8G or 800M (default: what the machine has "
     "available); a bake estimated above it stops before reading the meshes (exit 5)"},
};

// The listed maps, each once.
std::vector<BakeMap> listedMaps(const BakeJob& job) {
    std::vector<BakeMap> maps;
    for (BakeMap map : job.maps)
        if (std::find(maps.begin(), maps.end(), map) == maps.end()) maps.push_back(map);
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

bool blockFormatHoldsMap(BlockFormat format, BakeMap map, MapSpace space) {
    // bc5 keeps x and y and rebuilds z (block_texture.h): only unit tangent-space normals.
    if (format != BlockFormat::kBc5) return true;
    return map == BakeMap::kNormal || (map == BakeMap::kBentNormal && space == MapSpace::kTangent);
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

GreenConvention bakeJobGreen(const BakeJob& job) { return job.preset ? job.preset->green : job.y; }

std::string bakeJobGltfPath(const BakeJob& job) {
    if (!job.gltf.empty()) return job.gltf;
    const EnginePreset* preset = job.preset;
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
    const EnginePreset* preset = job.preset;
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
    std::vector<PackSpec> packs = job.packs;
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
    if (job.padding < 0 && job.padding != kPadFull)
        return usageError(source, "--padding takes a texel count or 'full'");
    if (job.bits != 8 && job.bits != 16 && job.bits != 32)
        return usageError(source, fmt::format("--bits {} is not 8, 16 or 32", job.bits));
    if (!job.groups.is_array()) return usageError(source, "--groups takes a list of groups");
    if (!job.groups.empty() && job.match == BakeMatch::kName)
        return usageError(source, "--groups lists the bake groups itself: leave out --match name");
    if (Result<std::vector<BakeGroupSpec>> specs = bakeGroupSpecs(job, source); !specs)
        return specs.error();
    if (job.aoRays < 0) return usageError(source, "--ao-rays must not be negative");
    const EnginePreset* preset = job.preset;
    if (job.maps.empty() && job.packs.empty() && !preset)
        return usageError(source, "the bake needs at least one --map, --pack or --preset");
    if (preset && job.y == GreenConvention::kDirectX && preset->green == GreenConvention::kOpenGl)
        return usageError(source,
                          fmt::format("--y dx conflicts with --preset {}, whose engine imports "
                                      "OpenGL (+Y) normal maps: leave out --y",
                                      preset->name));
    const std::vector<BakeFile> files = bakeJobFiles(job);
    for (size_t i = 0; i < files.size(); ++i)
        for (size_t j = 0; j < i; ++j)
            if (files[i].path == files[j].path)
                return usageError(source,
                                  fmt::format("two of the bake's files would be '{}': give the "
                                              "packs other names",
                                              files[i].path));
    const std::vector<BakeMap> maps = bakeJobMaps(job);
    if (job.format && !isBlockTextureExtension(job.output))
        return usageError(source,
                          "--format " + optionName(*job.format) + " needs a .dds or .ktx2 output");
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
        if (!f.map && job.format == BlockFormat::kBc5)
            return usageError(source,
                              fmt::format("--format bc5 cannot hold {} (bc5 holds tangent-space "
                                          "normal maps only): use --format bc7 or auto",
                                          what));
    }
    if (job.format)
        for (BakeMap m : listedMaps(job))
            if (!blockFormatHoldsMap(*job.format, m, job.space))
                return usageError(source,
                                  fmt::format("--format {0} cannot hold the {1} map ({0} holds "
                                              "tangent-space normal maps only): bake it in "
                                              "another run, or use --format bc7 or auto",
                                              optionName(*job.format), toString(m)));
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
