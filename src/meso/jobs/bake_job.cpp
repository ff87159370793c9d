#include <meso/jobs/bake_job.h>

#include <meso/jobs/option_names.h>
#include <meso/bake/bake_groups.h>
#include <meso/bake/cage.h>
#include <meso/bake/cage_distances.h>
#include <meso/bake/miss_report.h>
#include <meso/bake/padding.h>
#include <meso/bake/ray_scene.h>
#include <meso/core/atomic_file.h>
#include <meso/core/text.h>
#include <meso/io/texture/block_texture.h>
#include <meso/io/mesh/gltf_writer.h>
#include <meso/io/image/image_io.h>
#include <meso/io/mesh/mesh_io.h>
#include <meso/io/mesh/mesh_size.h>
#include <meso/maps/dither.h>
#include <meso/mesh/uv_stats.h>
#include <meso/tangent/tangent_space.h>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

namespace meso {

namespace {

// The triangles of UDIM tile `tile`, their UVs moved into [0, 1]² (for the UV statistics).
Mesh trianglesOfTile(const Mesh& mesh, int tile) {
    Mesh part;
    part.positions = mesh.positions;
    const glm::vec2 origin = udimTileOrigin(tile);
    part.uvSets.push_back(mesh.uvSets[0]);
    for (glm::vec2& uv : part.uvSets[0]) uv -= origin;
    const std::vector<glm::vec2>& uv = mesh.uvSets[0];
    for (size_t c = 0; c + 2 < mesh.indices.size(); c += 3)
        if (udimTileOf(uv[mesh.indices[c]], uv[mesh.indices[c + 1]], uv[mesh.indices[c + 2]]) ==
            tile)
            part.indices.insert(part.indices.end(), mesh.indices.begin() + std::ptrdiff_t(c),
                                mesh.indices.begin() + std::ptrdiff_t(c + 3));
    return part;
}

class Stopwatch {
public:
    double lap() {
        const auto now = std::chrono::steady_clock::now();
        const double s = std::chrono::duration<double>(now - mLast).count();
        mLast = now;
        return s;
    }

private:
    std::chrono::steady_clock::time_point mLast = std::chrono::steady_clock::now();
};

// Every output of the job for `tiles` (-1: the atlas), the glTF last.
std::vector<std::string> outputsOf(const BakeJob& job, const std::vector<int>& tiles) {
    std::vector<std::string> paths;
    const std::vector<BakeFile> files = bakeJobFiles(job);
    for (int tile : tiles)
        for (const BakeFile& f : files) paths.push_back(bakeTilePath(f.path, tile));
    if (const std::string gltf = bakeJobGltfPath(job); !gltf.empty()) paths.push_back(gltf);
    return paths;
}

// Loads the low mesh and warns about its UVs; the UDIM tiles it uses (or {-1}).
struct LowMeshes {
    Mesh read;    // as the file holds it
    Mesh tangent; // with MikkTSpace tangents
    std::vector<int> tiles;
};

Result<LowMeshes> loadLow(const BakeJob& job, int statsResolution,
                          const std::function<void(const std::string&)>& warn) {
    Result<Mesh> read = readMesh(job.low);
    if (!read) return read.error();
    if (!read->hasUvs())
        return inputError(job.low, "the low mesh has no UVs: a bake writes into its UV atlas, so "
                                   "unwrap it first (e.g. Blender's Smart UV Project) and export "
                                   "the UVs");
    LowMeshes low;
    low.tiles = {-1};
    if (job.udim) {
        const UdimTiles found = findUdimTiles(*read, 0);
        if (found.tiles.empty())
            return inputError(job.low, "no UV triangle lies in a UDIM tile (1001 to 2000: u in "
                                       "[0, 10), v in [0, 100))");
        if (found.outsideTriangles > 0)
            warn(fmt::format("{} UV triangles lie outside the UDIM tiles 1001 to 2000 (u < 0, "
                             "u >= 10 or v < 0): they are not baked ('{}')",
                             found.outsideTriangles, job.low));
        low.tiles = found.tiles;
    }
    // A part exported without UVs (its faces had none) has only zero-area UV triangles.
    if (read->hasParts() && read->trianglePart.size() == read->triangleCount()) {
        std::vector<double> uvArea(read->partNames.size(), 0.0);
        const std::vector<glm::vec2>& uv = read->uvSets[0];
        for (size_t t = 0; t < read->triangleCount(); ++t) {
            const glm::vec2 a = uv[read->indices[3 * t]], b = uv[read->indices[3 * t + 1]],
                            c = uv[read->indices[3 * t + 2]];
            const glm::vec2 e1 = b - a, e2 = c - a;
            uvArea[read->trianglePart[t]] += std::abs(double(e1.x * e2.y - e1.y * e2.x));
        }
        for (size_t p = 0; p < uvArea.size(); ++p)
            if (!(uvArea[p] > 0))
                warn(fmt::format("low part '{}' has no UVs (all its UV triangles have zero "
                                 "area): it is not baked ('{}')",
                                 read->partNames[p], job.low));
    }
    Result<Mesh> withFrames = withTangents(*read, TangentMethod::kMikkTSpace, 0, job.low);
    if (!withFrames) return withFrames.error();
    if (!job.udim) {
        const UvStats uv = computeUvStats(*read, 0, statsResolution);
        if (uv.outsideShare > 0)
            warn(fmt::format("{:.1f}% of the low mesh's UV area lies outside [0,1]²: those "
                             "texels are not baked (--udim bakes every UDIM tile) ('{}')",
                             100 * uv.outsideShare, job.low));
        if (uv.overlappedShare > 0)
            warn(fmt::format("{:.2f}% of the UV square is covered by overlapping triangles: "
                             "those texels show only the lowest-numbered triangle ('{}')",
                             100 * uv.overlappedShare, job.low));
    } else
        for (int tile : low.tiles) {
            const UvStats uv = computeUvStats(trianglesOfTile(*read, tile), 0, statsResolution);
            if (uv.overlappedShare > 0)
                warn(fmt::format("{:.2f}% of UDIM tile {} is covered by overlapping triangles: "
                                 "those texels show only the lowest-numbered triangle ('{}')",
                                 100 * uv.overlappedShare, tile, job.low));
        }
    low.read = std::move(*read);
    low.tangent = std::move(*withFrames);
    return low;
}

Result<CageCorners> buildCage(const BakeJob& job, const Mesh& low) {
    if (!job.cage.empty()) {
        Result<Mesh> cageMesh = readMesh(job.cage);
        if (!cageMesh) return cageMesh.error();
        return explicitCage(low, *cageMesh, job.cage);
    }
    const float diagonal = glm::length(computeBounds(low).extent());
    return extrudedCage(low, job.extrude >= 0 ? job.extrude : 0.01f * diagonal);
}

bool wantsAny(const std::vector<BakeMap>& maps, bool (*test)(BakeMap)) {
    return std::any_of(maps.begin(), maps.end(), test);
}

// Position maps read the whole high mesh's bounds from the attributes (a group's scene holds
// only its part).
bool readsAttributes(BakeMap m) { return bakeMapRow(m).highNeeds != kNeedsNothing; }
bool isUnitVectorMap(BakeMap m) { return bakeMapRow(m).unitVectors; }

bool hasNormalTexture(const Mesh& high) {
    return std::any_of(high.materials.begin(), high.materials.end(),
                       [](const MeshMaterial& m) { return !m.normalTexture.empty(); });
}

// A material's texture: colour ones linear, data ones as stored. An embedded one (GLB) is
// read from its bytes in memory (readImageBytes), never through a file.
Result<LoadedImage> readMaterialTexture(const MaterialTexture& texture, ColorSpace space) {
    if (texture.bytes.empty()) return readImage(texture.path, space);
    return readImageBytes(texture.bytes, texture.path, space);
}

// The textures a material channel reads, with what they are called in messages and how they
// are decoded.
struct ChannelTexture {
    BakeMap map;
    MaterialTexture MeshMaterial::*texture;
    Image MaterialImages::*image;
    const char* what;
    ColorSpace space;
};
constexpr ChannelTexture kChannelTextures[] = {
    {BakeMap::kBaseColor, &MeshMaterial::baseColorTexture, &MaterialImages::baseColor,
     "base-colour", ColorSpace::kSrgb},
    {BakeMap::kOpacity, &MeshMaterial::baseColorTexture, &MaterialImages::baseColor, "base-colour",
     ColorSpace::kSrgb},
    {BakeMap::kOpacity, &MeshMaterial::opacityTexture, &MaterialImages::opacity, "opacity",
     ColorSpace::kLinear},
    {BakeMap::kRoughness, &MeshMaterial::metallicRoughnessTexture,
     &MaterialImages::metallicRoughness, "metallic-roughness", ColorSpace::kLinear},
    {BakeMap::kRoughness, &MeshMaterial::roughnessTexture, &MaterialImages::roughness, "roughness",
     ColorSpace::kLinear},
    {BakeMap::kMetallic, &MeshMaterial::metallicRoughnessTexture,
     &MaterialImages::metallicRoughness, "metallic-roughness", ColorSpace::kLinear},
    {BakeMap::kMetallic, &MeshMaterial::metallicTexture, &MaterialImages::metallic, "metallic",
     ColorSpace::kLinear},
    {BakeMap::kEmissive, &MeshMaterial::emissiveTexture, &MaterialImages::emissive, "emissive",
     ColorSpace::kSrgb},
    {BakeMap::kOcclusion, &MeshMaterial::occlusionTexture, &MaterialImages::occlusion, "occlusion",
     ColorSpace::kLinear},
};

// The high mesh's attributes that the job's maps read, with their textures; what the mesh
// lacks is an error where the map would be meaningless, else a warning (a missing texture:
// its factor is used).
Result<HighAttributes> loadHighAttributes(const BakeJob& job, const Mesh& high,
                                          const std::vector<BakeMap>& maps,
                                          const std::function<void(const std::string&)>& warn) {
    const auto wants = [&](BakeMap m) {
        return std::find(maps.begin(), maps.end(), m) != maps.end();
    };
    if (wants(BakeMap::kVertexColor) && high.colorSets.empty())
        return inputError(job.high, "--map vertex-color needs vertex colours (OBJ 'v x y z r g "
                                    "b', PLY red green blue, glTF COLOR_0), and the high mesh "
                                    "has none");
    if (wants(BakeMap::kPartId) && !high.hasParts())
        warn(fmt::format("the high mesh has no named parts: its part-id map is one colour ('{}')",
                         job.high));
    if (!high.hasMaterials())
        for (BakeMap m : maps)
            if (bakeMapRow(m).highNeeds & kNeedsMaterials)
                warn(fmt::format("the high mesh has no materials: its {} map is one {} ('{}')",
                                 toString(m), isColorMap(m) ? "colour" : "value", job.high));
    if (wants(BakeMap::kOcclusion) &&
        std::none_of(high.materials.begin(), high.materials.end(),
                     [](const MeshMaterial& m) { return !m.occlusionTexture.empty(); }))
        warn(fmt::format("no material of the high mesh has an occlusion texture: its occlusion "
                         "map is white (1); --map ao traces the occlusion ('{}')",
                         job.high));
    std::vector<MaterialImages> images(high.materials.size());
    const bool normals = !job.ignoreHighNormalTextures && wantsAny(maps, isUnitVectorMap);
    for (size_t m = 0; m < high.materials.size(); ++m) {
        const MeshMaterial& material = high.materials[m];
        // Each texture once, however many maps read it.
        const auto load = [&](const MaterialTexture& texture, Image& image, const char* what,
                              ColorSpace space) {
            if (texture.empty() || !image.empty()) return;
            if (!high.hasUvs()) {
                warn(fmt::format("material '{}' has a {} texture but the high mesh has no UVs: "
                                 "its factor is used ('{}')",
                                 material.name, what, job.high));
                return;
            }
            Result<LoadedImage> read = readMaterialTexture(texture, space);
            if (!read) {
                warn(fmt::format("cannot read the {} texture of material '{}': {}; its factor "
                                 "is used",
                                 what, material.name, read.error().message()));
                return;
            }
            image = std::move(read->image);
        };
        for (const ChannelTexture& c : kChannelTextures)
            if (wants(c.map)) load(material.*c.texture, images[m].*c.image, c.what, c.space);
        if (normals) load(material.normalTexture, images[m].normal, "normal", ColorSpace::kLinear);
    }
    HighAttributes attributes =
        makeHighAttributes(high, std::move(images), wants(BakeMap::kCurvature), normals);
    const std::string ext = lowerExtension(job.high);
    attributes.srgbVertexColors = ext != ".gltf" && ext != ".glb";
    attributes.vertexColorsTintBaseColor = !attributes.srgbVertexColors;
    return attributes;
}

// Normal-map metadata, green flip, quantization and the write of one map.
class MapWriter {
public:
    MapWriter(const BakeJob& job, const RunBakeOptions& run, BakeJobResult& result)
        : mJob(job), mRun(run), mResult(result) {}

    Status write(const std::string& path, BakeMap map, int tile, Image& image, float lo, float hi) {
        const bool tangentSpace = map == BakeMap::kNormal ||
                                  (map == BakeMap::kBentNormal && mJob.space == MapSpace::kTangent);
        const bool directX = bakeJobGreen(mJob) == GreenConvention::kDirectX;
        if (tangentSpace && directX)
            for (size_t i = 0; i < image.pixelCount(); ++i)
                image.data()[3 * i + 1] = 1.0f - image.data()[3 * i + 1];
        if (mRun.keepImages) mResult.images.push_back({map, tile, path, image, {}});
        if (!mRun.writeFiles) return {};
        const int minimumBits = bakeMapRow(map).minimumBits;
        ImageWriteOptions write =
            writeOptions(path, minimumBits == 32 ? 32 : std::max(minimumBits, mJob.bits));
        // Colour maps are written sRGB-encoded, rounded (ids land on their palette codes).
        if (isColorMap(map)) write.space = ColorSpace::kSrgb;
        write.metadata["map"] = toString(map);
        if (tangentSpace) {
            write.metadata["green"] = directX ? "-y (DirectX)" : "+y (OpenGL)";
            write.metadata["tangent_space"] =
                "mikktspace, bitangent " + nameOf(bitangentNames(), mJob.bitangent);
        }
        if (map == BakeMap::kBentNormal) write.metadata["space"] = optionName(mJob.space);
        if (const auto it = mMapMetadata.find(map); it != mMapMetadata.end())
            for (const auto& [key, value] : it->second) write.metadata[key] = value;
        if (map == BakeMap::kHeight || map == BakeMap::kDisplacement) {
            write.metadata["height_min"] = fmt::format("{}", lo);
            write.metadata["height_max"] = fmt::format("{}", hi);
            write.metadata["units"] = map == BakeMap::kHeight ? "normalized to height_min .. "
                                                                "height_max mesh units"
                                                              : "mesh units";
        }
        return stageImage(path, image, write, !isColorMap(map));
    }

    // A packed file (bake_outputs.h): sRGB-encoded and rounded where it holds colour, else
    // linear data, dithered to 8 bits.
    Status writePacked(const std::string& path, const PackSpec& pack, int tile, Image& image) {
        if (mRun.keepImages)
            mResult.images.push_back({BakeMap::kNormal, tile, path, image, pack.name});
        if (!mRun.writeFiles) return {};
        ImageWriteOptions write = writeOptions(path, mJob.bits);
        if (pack.srgb) write.space = ColorSpace::kSrgb;
        std::string channels;
        for (const PackChannel& c : pack.channels)
            channels += (channels.empty() ? "" : ",") + toString(c);
        write.metadata["map"] = "packed";
        write.metadata["channels"] = channels;
        return stageImage(path, image, write, !pack.srgb);
    }

    // The options every file of the job shares.
    ImageWriteOptions writeOptions(const std::string& path, int bits) const {
        ImageWriteOptions write;
        write.bits = bits;
        write.blockFormat = mJob.format;
        write.bc7Quality = mJob.bc7Quality;
        write.zstdLevel = lowerExtension(path) == ".ktx2" ? mJob.zstd : 0;
        return write;
    }

    // Every file waits under its temporary name until all of the bake's are written.
    Status stageImage(const std::string& path, Image& image, const ImageWriteOptions& write,
                      bool dither) {
        if (write.bits == 8 && dither) image = ditheredTo8Bit(std::move(image), Dither::kOrdered);
        return writeImage(mFiles.stage(path).temporaryPath().string(), image, write);
    }

    // Where a written map lies until commit() (empty: not written).
    std::string stagedPath(const std::string& path) const {
        return mFiles.stagedPath(path).string();
    }

    // Stages one more file of the bake (the glTF), committed with the maps.
    const AtomicFile& stage(const std::string& path) { return mFiles.stage(path); }

    // Metadata per kind of map (the scales of curvature, thickness and position maps).
    void setMapMetadata(std::map<BakeMap, std::map<std::string, std::string>> metadata) {
        mMapMetadata = std::move(metadata);
    }

    // Renames every staged file into place (AtomicFileSet::commit).
    Status commit() { return mFiles.commit(); }

private:
    const BakeJob& mJob;
    const RunBakeOptions& mRun;
    BakeJobResult& mResult;
    AtomicFileSet mFiles; // removed unless committed
    std::map<BakeMap, std::map<std::string, std::string>> mMapMetadata;
};

nlohmann::json summaryJson(const BakeJobResult& r, const double (&seconds)[5], bool udim,
                           const std::string& rays) {
    nlohmann::json j;
    nlohmann::json reach = nlohmann::json::array();
    for (const BakeReach& g : r.reach) {
        nlohmann::json entry = {
            {"front", g.frontMeshUnits}, {"back", g.backMeshUnits}, {"measured", g.measured}};
        if (!g.group.empty()) entry["group"] = g.group;
        reach.push_back(entry);
    }
    j["reach"] = reach;
    j["ray_directions"] = rays;
    j["texels"] = r.stats.coveredTexels;
    j["rays"] = r.stats.rays;
    j["hits"] = r.stats.hits;
    j["misses"] = r.stats.misses;
    j["ao_rays"] = r.stats.aoRays;
    j["thickness_rays"] = r.stats.thicknessRays;
    j["seconds"] = {{"load", seconds[0]},
                    {"bvh", seconds[1]},
                    {"rays", seconds[2]},
                    {"pad", seconds[3]},
                    {"write", seconds[4]}};
    j["rays_per_second"] =
        seconds[2] > 0 ? double(r.stats.rays + r.stats.aoRays + r.stats.thicknessRays) / seconds[2]
                       : 0;
    j["height_range"] = {r.heightMinMeshUnits, r.heightMaxMeshUnits};
    // The process's peak so far (the bake's own where nothing else ran before it) beside the
    // estimate it was held against.
    j["memory"] = {{"peak_bytes", peakResidentBytes()}, {"estimated_bytes", r.estimatedPeakBytes}};
    if (udim) j["udim_tiles"] = r.udimTiles;
    j["outputs"] = r.outputs;
    return j;
}

// The low mesh's glTF material: every file glTF has a slot for, where it is a PNG
// (validateBakeJob makes sure the normal map is). Base colour: the base-color map, or a pack of
// its R, G, B (and opacity in A: alpha as the high's materials blend or mask); occlusion: a file
// with ao or occlusion in R; metallic-roughness: a pack with roughness in G and metallic in B
// (glTF reads those channels of it); emission: the emissive map.
GltfMaterial bakedGltfMaterial(const BakeJob& job, const Mesh* high) {
    GltfMaterial material;
    const auto channelIs = [](const BakeFile& f, size_t i, std::initializer_list<BakeMap> maps) {
        if (f.map) return i == 0 && std::find(maps.begin(), maps.end(), *f.map) != maps.end();
        if (i >= f.pack.channels.size()) return false;
        const PackChannel& c = f.pack.channels[i];
        return c.map && !c.inverted && std::find(maps.begin(), maps.end(), *c.map) != maps.end();
    };
    bool alpha = false;
    for (const BakeFile& f : bakeJobFiles(job)) {
        if (lowerExtension(f.path) != ".png") continue;
        if (f.map == BakeMap::kNormal) material.normalTexture = f.path;
        if (f.map == BakeMap::kEmissive)
            material.emissiveTexture = f.path, material.emissiveFactor = glm::vec3(1.0f);
        if ((f.map == BakeMap::kBaseColor ||
             (!f.map && f.pack.srgb && f.pack.channels[0].map == BakeMap::kBaseColor)) &&
            material.baseColorTexture.empty()) {
            material.baseColorTexture = f.path;
            alpha = channelIs(f, 3, {BakeMap::kOpacity});
        }
        if (material.occlusionTexture.empty() &&
            channelIs(f, 0, {BakeMap::kAmbientOcclusion, BakeMap::kOcclusion}))
            material.occlusionTexture = f.path;
        if (material.metallicRoughnessTexture.empty() && !f.map &&
            channelIs(f, 1, {BakeMap::kRoughness}) && channelIs(f, 2, {BakeMap::kMetallic})) {
            material.metallicRoughnessTexture = f.path;
            material.metallicFactor = material.roughnessFactor = 1;
        }
    }
    if (alpha && high) {
        const auto mode = [&](AlphaMode m) {
            return std::find_if(high->materials.begin(), high->materials.end(),
                                [&](const MeshMaterial& x) { return x.alphaMode == m; });
        };
        if (const auto mask = mode(AlphaMode::kMask); mask != high->materials.end())
            material.alphaMode = GltfAlphaMode::kMask, material.alphaCutoff = mask->alphaCutoff;
        else if (mode(AlphaMode::kBlend) != high->materials.end())
            material.alphaMode = GltfAlphaMode::kBlend;
    }
    return material;
}

} // namespace

Result<BakeJobMemory> estimateBakeJobMemory(const BakeJob& job) {
    BakeJobMemory memory;
    BakeMemoryInputs& in = memory.inputs;
    Result<MeshSize> high = peekMeshSize(job.high);
    if (!high) return high.error();
    Result<MeshSize> low = peekMeshSize(job.low);
    if (!low) return low.error();
    in.high = *high, in.low = *low;
    in.highExtension = lowerExtension(job.high);
    in.width = job.width > 0 ? job.width : job.size;
    in.height = job.height > 0 ? job.height : job.size;
    in.maps = bakeJobMaps(job);
    in.keepsWholeHigh =
        job.match == BakeMatch::kName || !job.groups.empty() || wantsAny(in.maps, readsAttributes);
    memory.estimate = estimateBakeMemory(in);
    if (job.memoryLimit)
        memory.limit = MemoryLimit{*job.memoryLimit, "--memory-limit"};
    else
        memory.limit = availableMemory();
    return memory;
}

Result<BakeJobResult> runBakeJob(const BakeJob& job, const RunBakeOptions& run) {
    if (Status s = validateBakeJob(job); !s) return s.error();
    const auto warn = [&run](const std::string& message) {
        if (run.warning) run.warning(message);
    };
    Stopwatch clock;
    double seconds[5] = {}; // load, bvh, rays, pad, write
    const int width = job.width > 0 ? job.width : job.size;
    const int height = job.height > 0 ? job.height : job.size;
    const int padding = job.padding;
    const std::vector<BakeMap> maps = bakeJobMaps(job);
    const std::vector<BakeFile> files = bakeJobFiles(job);

    std::vector<std::string> inputs{job.high, job.low};
    if (!job.cage.empty()) inputs.push_back(job.cage);
    if (!job.skewMask.empty()) inputs.push_back(job.skewMask);
    // The memory it will need, stated before any mesh is read. A header that cannot be read
    // leaves the estimate out: the reader then names the problem as it always has.
    Result<BakeJobMemory> memory = estimateBakeJobMemory(job);
    if (memory && memory->limit && memory->estimate.peak() > memory->limit->bytes) {
        const std::string advice = bakeMemoryAdvice(memory->inputs, memory->limit->bytes);
        return failure(ErrorKind::kMissingFeature, job.high,
                       fmt::format("the bake needs about {} of memory at its peak and {} is "
                                   "available ({}); no mesh was loaded and nothing written{}",
                                   formatByteSize(memory->estimate.peak()),
                                   formatByteSize(memory->limit->bytes), memory->limit->source,
                                   advice.empty() ? "" : "; what would fit: " + advice));
    }
    BakeJobResult result;
    result.estimatedPeakBytes = memory ? memory->estimate.peak() : 0;
    // UDIM names need the UVs first.
    if (!job.udim && run.writeFiles)
        if (Status s = checkOutputs(outputsOf(job, {-1}), inputs); !s) return s.error();

    const int statsResolution = std::min(1024, std::max(width, height));
    Result<LowMeshes> low = loadLow(job, statsResolution, warn);
    if (!low) return low.error();
    const std::vector<int>& tiles = low->tiles;
    if (job.udim) result.udimTiles = tiles;
    result.outputs = outputsOf(job, tiles);
    if (job.udim && run.writeFiles)
        if (Status s = checkOutputs(result.outputs, inputs); !s) return s.error();
    Result<Mesh> high = readMesh(job.high);
    if (!high) return high.error();
    std::optional<HighAttributes> attributes;
    // Maps of normals read the high's normal textures where its materials have them.
    if (wantsAny(maps, readsAttributes) ||
        (!job.ignoreHighNormalTextures && wantsAny(maps, isUnitVectorMap) &&
         hasNormalTexture(*high))) {
        Result<HighAttributes> loaded = loadHighAttributes(job, *high, maps, warn);
        if (!loaded) return loaded.error();
        attributes.emplace(std::move(*loaded));
    }
    Result<CageCorners> cage = buildCage(job, low->read);
    if (!cage) return cage.error();
    seconds[0] = clock.lap();

    const Bounds highBounds = computeBounds(*high);
    // --match none: one scene of the whole high mesh, as always; name: one scene per group.
    RaySceneOptions sceneOptions;
    sceneOptions.ignoreBackfaces = job.ignoreBackfaces;
    std::optional<RayScene> scene;
    std::vector<BakeGroup> groups;
    std::vector<RayScene> groupScenes;
    if (job.match == BakeMatch::kName || !job.groups.empty()) {
        Result<std::vector<BakeGroup>> matched =
            job.groups.empty() ? matchPartsByName(low->tangent, *high, job.low, job.high, warn)
                               : explicitGroups(low->tangent, *high, *bakeGroupSpecs(job), job.low,
                                                job.high, warn);
        if (!matched) return matched.error();
        groups = std::move(*matched);
        // The groups' scenes share one copy of the high, moved in where no attribute needs it.
        Mesh geometry;
        if (attributes) {
            geometry.positions = high->positions;
            geometry.normals = high->normals;
            geometry.indices = high->indices;
        } else {
            geometry = std::move(*high);
            *high = Mesh();
        }
        Result<std::vector<RayScene>> s =
            buildGroupScenes(std::move(geometry), groups, job.high, sceneOptions);
        if (!s) return s.error();
        groupScenes = std::move(*s);
    } else {
        // Nothing but the scene reads the high mesh: it moves into the scene, held once.
        Result<RayScene> s = attributes ? RayScene::build(*high, job.high, sceneOptions)
                                        : RayScene::build(std::move(*high), job.high, sceneOptions);
        if (!s) return s.error();
        scene.emplace(std::move(*s));
    }
    // The reach: a flag given wins, then --extrude, then what the meshes measure (per group).
    // A cage mesh keeps its own distances.
    const auto resolveReach = [&](const std::string& name, float groupFront, float groupBack,
                                  float groupExtrude, std::span<const uint8_t> lowTriangles,
                                  const RayScene& highPart) {
        BakeReach r;
        r.group = name;
        const float extrude = groupExtrude >= 0 ? groupExtrude : job.extrude;
        r.frontMeshUnits = groupFront >= 0     ? groupFront
                           : job.maxFront >= 0 ? job.maxFront
                                               : extrude;
        r.backMeshUnits = groupBack >= 0 ? groupBack : job.maxBack >= 0 ? job.maxBack : extrude;
        if (job.cage.empty() && (r.frontMeshUnits < 0 || r.backMeshUnits < 0)) {
            const CageDistances m = measureCageDistances(low->tangent, lowTriangles,
                                                         highPart.mesh(), highPart.indexRows());
            if (r.frontMeshUnits < 0) r.frontMeshUnits = m.frontMeshUnits;
            if (r.backMeshUnits < 0) r.backMeshUnits = m.backMeshUnits;
            r.measured = true;
        }
        return r;
    };
    if (scene) // the scene holds the high now (it was moved in where no attribute needs it)
        result.reach.push_back(resolveReach("", -1, -1, -1, {}, *scene));
    else if (job.cage.empty())
        for (size_t i = 0; i < groups.size(); ++i) {
            BakeGroup& g = groups[i];
            result.reach.push_back(resolveReach(g.name, g.maxFront, g.maxBack, g.extrude,
                                                g.lowTriangles, groupScenes[i]));
            g.maxFront = result.reach.back().frontMeshUnits;
            g.maxBack = result.reach.back().backMeshUnits;
            g.extrude = -1; // the reach is set: the shared cage gives the directions
        }
    else
        for (const BakeGroup& g : groups)
            result.reach.push_back(BakeReach{g.name, g.maxFront >= 0 ? g.maxFront : job.maxFront,
                                             g.maxBack >= 0 ? g.maxBack : job.maxBack, false});
    std::optional<LoadedImage> skewMask;
    if (!job.skewMask.empty()) {
        Result<LoadedImage> mask = readImage(job.skewMask);
        if (!mask) return mask.error();
        skewMask.emplace(std::move(*mask));
    }
    seconds[1] = clock.lap();

    BakeOptions options;
    if (scene) {
        options.maxFrontMeshUnits = result.reach[0].frontMeshUnits;
        options.maxBackMeshUnits = result.reach[0].backMeshUnits;
    } else {
        options.maxFrontMeshUnits = job.maxFront;
        options.maxBackMeshUnits = job.maxBack;
    }
    // A cage mesh sets the directions itself unless asked otherwise.
    options.rays = !job.cage.empty() && job.rays == RayMode::kAuto ? RayMode::kAveraged : job.rays;
    options.skewMask = skewMask ? &skewMask->image : nullptr;
    options.width = width, options.height = height;
    options.samplesPerTexel = job.samples;
    options.maps = maps;
    options.bitangent = job.bitangent;
    options.aoRays = job.aoRays;
    const float highDiagonal = glm::length(highBounds.extent());
    options.aoDistanceMeshUnits = job.aoDistance > 0 ? job.aoDistance : 0.1f * highDiagonal;
    options.curvatureScaleMeshUnits =
        job.curvatureScale > 0 ? job.curvatureScale : 0.01f * highDiagonal;
    options.thicknessDistanceMeshUnits =
        job.thicknessDistance > 0 ? job.thicknessDistance : 0.1f * highDiagonal;
    options.bentNormalObjectSpace = job.space == MapSpace::kObject;
    options.attributes = attributes ? &*attributes : nullptr;
    std::map<BakeMap, std::map<std::string, std::string>> mapMetadata;
    const auto wants = [&](BakeMap m) {
        return std::find(maps.begin(), maps.end(), m) != maps.end();
    };
    if (wants(BakeMap::kCurvature))
        mapMetadata[BakeMap::kCurvature]["curvature_scale"] =
            fmt::format("{}", options.curvatureScaleMeshUnits);
    if (wants(BakeMap::kThickness))
        mapMetadata[BakeMap::kThickness]["thickness_distance"] =
            fmt::format("{}", options.thicknessDistanceMeshUnits);
    if (wants(BakeMap::kPosition)) {
        const Bounds b = attributes ? attributes->bounds : highBounds;
        mapMetadata[BakeMap::kPosition]["position_min"] =
            fmt::format("{} {} {}", b.min.x, b.min.y, b.min.z);
        mapMetadata[BakeMap::kPosition]["position_max"] =
            fmt::format("{} {} {}", b.max.x, b.max.y, b.max.z);
    }

    bool heightSeen = false;
    // The misses of every tile, explained once the bake is done (miss_report.h).
    std::vector<uint32_t> missesPerTriangle;
    std::vector<MissedSample> missedSamples;
    std::optional<MissReport> missReport;
    const auto explain = [&] {
        if (missReport || result.stats.misses == 0) return;
        std::vector<MissScene> missScenes;
        if (scene)
            missScenes.push_back({&*scene, options.maxFrontMeshUnits, options.maxBackMeshUnits,
                                  rayDirectionsOf(low->tangent, *cage, options)});
        else
            for (size_t g = 0; g < groups.size(); ++g) {
                BakeOptions groupOptions = options;
                if (groups[g].maxFront >= 0) groupOptions.maxFrontMeshUnits = groups[g].maxFront;
                if (groups[g].maxBack >= 0) groupOptions.maxBackMeshUnits = groups[g].maxBack;
                missScenes.push_back({&groupScenes[g], groupOptions.maxFrontMeshUnits,
                                      groupOptions.maxBackMeshUnits,
                                      rayDirectionsOf(low->tangent, *cage, groupOptions)});
            }
        missReport = explainMisses(low->tangent, *cage, missesPerTriangle, missedSamples,
                                   missScenes, options.uvSet, job.udim);
        warn(missWarning(*missReport, result.stats.rays));
    };
    const auto reportSummary = [&] {
        explain();
        result.summary = summaryJson(result, seconds, job.udim, toString(options.rays));
        if (missReport) result.summary["miss_report"] = missReportJson(*missReport);
        if (run.summary) run.summary(result.summary);
    };
    // The totals' verdict; nothing is committed before it.
    const auto refusal = [&]() -> std::optional<Error> {
        if (result.stats.coveredTexels == 0)
            return inputError(job.low, job.udim ? "no texel of the target lies inside the low "
                                                  "mesh's UV triangles in any UDIM tile"
                                                : "no texel of the target lies inside the low "
                                                  "mesh's UV triangles (are its UVs inside "
                                                  "[0,1]²? --udim bakes UDIM tiles)");
        if (result.stats.hits == 0 && !job.allowMisses)
            return failure(ErrorKind::kFailure, job.high,
                           "every ray missed the high mesh (nothing written; check --extrude, "
                           "--max-front and --max-back, or pass --allow-misses)");
        return std::nullopt;
    };

    // Height maps of several UDIM tiles share one range: they wait for the last tile.
    struct PendingHeight {
        std::string path;
        int tile;
        Image image;
        std::vector<uint8_t> coverage;
        float lo, hi; // the tile's own range, which bakeMaps normalized it with
    };
    std::vector<PendingHeight> pendingHeights;
    const bool shareHeightRange = tiles.size() > 1;
    MapWriter writer(job, run, result);
    writer.setMapMetadata(std::move(mapMetadata));
    for (int tile : tiles) {
        options.udimTile = tile;
        BakeOutput baked = scene
                               ? bakeMaps(low->tangent, *cage, *scene, options)
                               : bakeGroupedMaps(low->tangent, *cage, groups, groupScenes, options);
        seconds[2] += clock.lap();
        BakeStats& stats = result.stats;
        stats.coveredTexels += baked.stats.coveredTexels;
        stats.rays += baked.stats.rays;
        stats.hits += baked.stats.hits;
        stats.misses += baked.stats.misses;
        stats.aoRays += baked.stats.aoRays;
        stats.thicknessRays += baked.stats.thicknessRays;
        if (!baked.missesPerTriangle.empty()) {
            missesPerTriangle.resize(baked.missesPerTriangle.size(), 0);
            for (size_t t = 0; t < missesPerTriangle.size(); ++t)
                missesPerTriangle[t] += baked.missesPerTriangle[t];
            missedSamples.insert(missedSamples.end(), baked.missedSamples.begin(),
                                 baked.missedSamples.end());
        }
        if (baked.stats.hits > 0) { // the shared range spans every tile's hits
            result.heightMinMeshUnits =
                heightSeen ? std::min(result.heightMinMeshUnits, baked.heightMinMeshUnits)
                           : baked.heightMinMeshUnits;
            result.heightMaxMeshUnits =
                heightSeen ? std::max(result.heightMaxMeshUnits, baked.heightMaxMeshUnits)
                           : baked.heightMaxMeshUnits;
            heightSeen = true;
        }
        if (!shareHeightRange)
            if (std::optional<Error> e = refusal()) {
                reportSummary();
                return *e;
            }

        // Each map pads from the bake's coverage; the last one may use it up.
        std::vector<size_t> padded;
        for (size_t m = 0; m < maps.size(); ++m)
            if (maps[m] != BakeMap::kMissMask) padded.push_back(m);
        for (size_t m = 0; m < maps.size(); ++m)
            if (maps[m] == BakeMap::kHeight && shareHeightRange) {
                pendingHeights.push_back(PendingHeight{
                    bakeOutputPath(job, maps[m], tile), tile, std::move(baked.maps[m]),
                    std::vector<uint8_t>(baked.coverage.begin(), baked.coverage.end()),
                    baked.heightMinMeshUnits, baked.heightMaxMeshUnits});
                std::erase(padded, m);
            }
        for (size_t m : padded) {
            std::vector<uint8_t> copy;
            if (m != padded.back()) copy.assign(baked.coverage.begin(), baked.coverage.end());
            padImage(baked.maps[m],
                     m != padded.back() ? std::span<uint8_t>(copy)
                                        : std::span<uint8_t>(baked.coverage),
                     padding, bakeMapRow(maps[m]).pad);
        }
        seconds[3] += clock.lap();
        // Packed files first: writing a map quantizes its image in place.
        const auto imageOf = [&](BakeMap map) -> const Image& {
            return baked.maps[size_t(std::find(maps.begin(), maps.end(), map) - maps.begin())];
        };
        for (const BakeFile& f : files) {
            if (f.map) continue;
            Image packed = composePackedImage(f.pack, width, height, imageOf);
            if (Status s = writer.writePacked(bakeTilePath(f.path, tile), f.pack, tile, packed); !s)
                return s.error();
        }
        // Maps baked only for packs: kept for the caller where asked (Python's bake).
        if (run.keepImages)
            for (size_t m = 0; m < maps.size(); ++m)
                if (std::none_of(files.begin(), files.end(),
                                 [&](const BakeFile& f) { return f.map == maps[m]; }))
                    result.images.push_back({maps[m], tile, {}, baked.maps[m], {}});
        for (const BakeFile& f : files) {
            if (!f.map || (*f.map == BakeMap::kHeight && shareHeightRange)) continue;
            const size_t m = size_t(std::find(maps.begin(), maps.end(), *f.map) - maps.begin());
            if (Status s = writer.write(bakeTilePath(f.path, tile), maps[m], tile, baked.maps[m],
                                        baked.heightMinMeshUnits, baked.heightMaxMeshUnits);
                !s)
                return s.error();
        }
        seconds[4] += clock.lap();
    }
    if (shareHeightRange) {
        if (std::optional<Error> e = refusal()) {
            reportSummary();
            return *e; // the staged files are removed
        }
        const float lo = result.heightMinMeshUnits, hi = result.heightMaxMeshUnits;
        for (PendingHeight& h : pendingHeights) {
            // From the tile's range to the shared one (a tile without a range holds 0.5).
            float* values = h.image.data();
            for (size_t t = 0; t < h.coverage.size(); ++t) {
                if (!h.coverage[t]) continue;
                const float meshUnits = h.hi > h.lo ? h.lo + values[t] * (h.hi - h.lo) : h.lo;
                values[t] = hi > lo ? (meshUnits - lo) / (hi - lo) : 0.5f;
            }
            padImage(h.image, h.coverage, padding, PadBlend::kMean);
            if (Status s = writer.write(h.path, BakeMap::kHeight, h.tile, h.image, lo, hi); !s)
                return s.error();
        }
        seconds[4] += clock.lap();
    }
    if (const std::string gltfPath = bakeJobGltfPath(job); !gltfPath.empty() && run.writeFiles) {
        // The .glb embeds the maps' bytes, read from where they wait; a .gltf names them by
        // their final names (the temporaries lie in the same folder).
        GltfWriteOptions gltf;
        gltf.material = bakedGltfMaterial(job, attributes ? attributes->mesh : nullptr);
        for (const std::string* texture :
             {&gltf.material.normalTexture, &gltf.material.occlusionTexture,
              &gltf.material.baseColorTexture, &gltf.material.metallicRoughnessTexture,
              &gltf.material.emissiveTexture})
            if (const std::string staged = writer.stagedPath(*texture); !staged.empty())
                gltf.stagedTextures[*texture] = staged;
        const AtomicFile& staged = writer.stage(gltfPath);
        if (Status s = writeGltf(staged.temporaryPath().string(), low->tangent, gltf); !s) {
            Error e = s.error();
            if (e.file == staged.temporaryPath().string()) e.file = gltfPath;
            return e;
        }
        seconds[4] += clock.lap();
    }
    // Every file of the bake is whole: only now do they take their names.
    if (run.writeFiles)
        if (Status s = writer.commit(); !s) return s.error();
    if (!run.writeFiles) result.outputs.clear();
    reportSummary();
    return result;
}

} // namespace meso
