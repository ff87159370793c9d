// meso bake: normal, height, displacement, AO and miss maps of a high mesh in a low mesh's UV
// atlas (src/meso/bake/). Loads both meshes, builds MikkTSpace tangents and the cage, casts,
// pads and writes every requested map in one pass; --gltf also writes the low mesh with the
// exact tangents used and the normal map bound.
#include "command.h"

#include <meso/bake/baker.h>
#include <meso/bake/cage.h>
#include <meso/bake/padding.h>
#include <meso/bake/ray_scene.h>
#include <meso/core/atomic_file.h>
#include <meso/io/gltf_writer.h>
#include <meso/io/image_io.h>
#include <meso/io/mesh_io.h>
#include <meso/maps/dither.h>
#include <meso/mesh/uv_stats.h>
#include <meso/tangent/tangent_space.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

// Returns the CLI exit code of a failed Status from the enclosing command.
#define MESO_TRY_CLI(expr)                                                                         \
    do {                                                                                           \
        if (::meso::Status mesoStatus_ = (expr); !mesoStatus_)                                     \
            return reportError(mesoStatus_.error());                                               \
    } while (0)

namespace meso::cli {

namespace {

struct BakeCommandOptions {
    std::string high, low, output, cage, gltf;
    std::vector<std::string> maps{"normal"};
    int size = 1024, width = 0, height = 0;
    int samples = 1;
    float extrude = -1, maxFront = -1, maxBack = -1;
    std::string padding = "16";
    std::string y = "gl";
    int bits = 8;
    std::string bitangent = "per-pixel";
    int aoRays = 16;
    float aoDistance = -1;
    bool json = false;
    bool allowMisses = false;
    bool udim = false;
};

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

BakeMap parseMap(const std::string& name) {
    for (BakeMap m : {BakeMap::kNormal, BakeMap::kObjectNormal, BakeMap::kHeight,
                      BakeMap::kDisplacement, BakeMap::kAmbientOcclusion, BakeMap::kMissMask})
        if (name == toString(m)) return m;
    return BakeMap::kNormal;
}

bool isFloatExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".exr" || ext == ".tif" || ext == ".tiff";
}

// OUT itself for one map; OUT's stem + "_<map>" for several (displacement in .exr where OUT's
// format holds no floats). A UDIM tile replaces "<UDIM>" in the name, or goes before the
// extension: low.png -> low.1001.png, low_normal.1001.png.
std::string outputPath(const BakeCommandOptions& o, BakeMap map, int udimTile = -1) {
    std::filesystem::path p(o.output);
    std::string ext = p.extension().string();
    if (o.maps.size() > 1 && map == BakeMap::kDisplacement && !isFloatExtension(o.output))
        ext = ".exr";
    std::string stem = p.stem().string();
    if (o.maps.size() > 1) stem += std::string("_") + toString(map);
    if (udimTile >= 0) {
        const std::string tile = std::to_string(udimTile);
        const size_t token = stem.find("<UDIM>");
        if (token != std::string::npos)
            stem.replace(token, 6, tile);
        else
            stem += "." + tile;
    }
    if (o.maps.size() == 1 && udimTile < 0) return o.output;
    return (p.parent_path() / (stem + ext)).string();
}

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

Error usageError(std::string problem) {
    Error e;
    e.problem = std::move(problem);
    e.code = ExitCode::kUsage;
    return e;
}

int runBake(const BakeCommandOptions& o) {
    Stopwatch clock;
    const int width = o.width > 0 ? o.width : o.size, height = o.height > 0 ? o.height : o.size;
    if (width > kMaxImageSide || height > kMaxImageSide || width <= 0 || height <= 0)
        return reportError(
            usageError(fmt::format("the target size {} x {} is outside 1 .. {} texels per side",
                                   width, height, kMaxImageSide)));
    const int grid = int(std::lround(std::sqrt(double(o.samples))));
    if (o.samples < 1 || grid * grid != o.samples)
        return reportError(usageError(fmt::format(
            "--samples {} is not a square number (use 1, 4, 9, 16, 25, 36, 49 or 64)", o.samples)));
    int padding = kPadFull;
    if (o.padding != "full") {
        try {
            size_t used = 0;
            padding = std::stoi(o.padding, &used);
            if (used != o.padding.size() || padding < 0) throw std::invalid_argument("");
        } catch (const std::exception&) {
            return reportError(
                usageError("--padding takes a texel count or 'full', not '" + o.padding + "'"));
        }
    }
    std::vector<BakeMap> maps;
    for (const std::string& m : o.maps) {
        const BakeMap map = parseMap(m);
        if (std::find(maps.begin(), maps.end(), map) == maps.end()) maps.push_back(map);
    }
    if (o.bits == 32 && !isFloatExtension(o.output))
        return reportError(usageError("--bits 32 writes floats: name an .exr or .tif output"));
    if (maps.size() == 1 && maps[0] == BakeMap::kDisplacement && !isFloatExtension(o.output))
        return reportError(usageError(
            "a displacement map holds mesh units as floats: name an .exr or .tif output"));
    if (!o.gltf.empty()) {
        const auto normal = std::find(maps.begin(), maps.end(), BakeMap::kNormal);
        if (normal == maps.end())
            return reportError(usageError("--gltf binds the normal map: add --map normal"));
        std::string ext =
            std::filesystem::path(outputPath(o, BakeMap::kNormal)).extension().string();
        if (ext != ".png" || o.bits == 32)
            return reportError(usageError("--gltf needs the normal map as an 8- or 16-bit .png"));
    }

    if (o.udim && !o.gltf.empty())
        return reportError(usageError("--gltf binds one normal map, and glTF has no UDIM tiles: "
                                      "leave out --udim or --gltf"));

    std::vector<std::string> inputs{o.high, o.low};
    if (!o.cage.empty()) inputs.push_back(o.cage);
    std::vector<int> tiles{-1}; // -1: the [0, 1]² atlas into one set of files
    auto outputsOf = [&](const std::vector<int>& tileList) {
        std::vector<std::string> paths;
        for (int tile : tileList)
            for (BakeMap m : maps) paths.push_back(outputPath(o, m, tile));
        if (!o.gltf.empty()) paths.push_back(o.gltf);
        return paths;
    };
    std::vector<std::string> outputs = outputsOf(tiles);
    if (!o.udim) MESO_TRY_CLI(checkOutputs(outputs, inputs)); // UDIM names need the UVs first

    // Load.
    Result<Mesh> lowRead = readMesh(o.low);
    if (!lowRead) return reportError(lowRead.error());
    if (!lowRead->hasUvs())
        return reportError(inputError(o.low, "the low mesh has no UVs: a bake writes into its UV "
                                             "atlas, so unwrap it first (e.g. Blender's Smart UV "
                                             "Project) and export the UVs"));
    if (o.udim) {
        const UdimTiles found = findUdimTiles(*lowRead, 0);
        if (found.tiles.empty())
            return reportError(inputError(o.low, "no UV triangle lies in a UDIM tile (1001 to "
                                                 "2000: u in [0, 10), v in [0, 100))"));
        if (found.outsideTriangles > 0)
            warn(fmt::format("{} UV triangles lie outside the UDIM tiles 1001 to 2000 (u < 0, "
                             "u >= 10 or v < 0): they are not baked ('{}')",
                             found.outsideTriangles, o.low));
        tiles = found.tiles;
        outputs = outputsOf(tiles);
        MESO_TRY_CLI(checkOutputs(outputs, inputs));
    }
    Result<Mesh> high = readMesh(o.high);
    if (!high) return reportError(high.error());
    Result<Mesh> low = withTangents(*lowRead, TangentMethod::kMikkTSpace, 0, o.low);
    if (!low) return reportError(low.error());
    const int statsResolution = std::min(1024, std::max(width, height));
    if (!o.udim) {
        const UvStats uv = computeUvStats(*lowRead, 0, statsResolution);
        if (uv.outsideShare > 0)
            warn(fmt::format("{:.1f}% of the low mesh's UV area lies outside [0,1]²: those "
                             "texels are not baked (--udim bakes every UDIM tile) ('{}')",
                             100 * uv.outsideShare, o.low));
        if (uv.overlappedShare > 0)
            warn(fmt::format("{:.2f}% of the UV square is covered by overlapping triangles: "
                             "those texels show only the lowest-numbered triangle ('{}')",
                             100 * uv.overlappedShare, o.low));
    } else
        for (int tile : tiles) {
            const UvStats uv = computeUvStats(trianglesOfTile(*lowRead, tile), 0, statsResolution);
            if (uv.overlappedShare > 0)
                warn(fmt::format("{:.2f}% of UDIM tile {} is covered by overlapping triangles: "
                                 "those texels show only the lowest-numbered triangle ('{}')",
                                 100 * uv.overlappedShare, tile, o.low));
        }
    CageCorners cage;
    const Bounds lowBounds = computeBounds(*lowRead);
    const float diagonal = glm::length(lowBounds.extent());
    if (!o.cage.empty()) {
        Result<Mesh> cageMesh = readMesh(o.cage);
        if (!cageMesh) return reportError(cageMesh.error());
        Result<CageCorners> c = explicitCage(*lowRead, *cageMesh, o.cage);
        if (!c) return reportError(c.error());
        cage = std::move(*c);
    } else {
        cage = extrudedCage(*lowRead, o.extrude >= 0 ? o.extrude : 0.01f * diagonal);
    }
    const double loadSeconds = clock.lap();

    Result<RayScene> scene = RayScene::build(*high, o.high);
    if (!scene) return reportError(scene.error());
    const double bvhSeconds = clock.lap();

    BakeOptions options;
    options.width = width, options.height = height;
    options.samplesPerTexel = o.samples;
    options.maps = maps;
    options.maxFrontMeshUnits = o.maxFront;
    options.maxBackMeshUnits = o.maxBack;
    options.bitangent =
        o.bitangent == "per-vertex" ? BitangentMode::kPerVertex : BitangentMode::kPerPixel;
    options.aoRays = o.aoRays;
    options.aoDistanceMeshUnits =
        o.aoDistance > 0 ? o.aoDistance : 0.1f * glm::length(computeBounds(*high).extent());

    BakeStats stats;
    float heightMin = 0, heightMax = 0;
    bool heightSeen = false;
    double raySeconds = 0, padSeconds = 0, writeSeconds = 0;
    auto summary = [&]() {
        nlohmann::json j;
        j["texels"] = stats.coveredTexels;
        j["rays"] = stats.rays;
        j["hits"] = stats.hits;
        j["misses"] = stats.misses;
        j["ao_rays"] = stats.aoRays;
        j["seconds"] = {{"load", loadSeconds},
                        {"bvh", bvhSeconds},
                        {"rays", raySeconds},
                        {"pad", padSeconds},
                        {"write", writeSeconds}};
        j["rays_per_second"] = raySeconds > 0 ? double(stats.rays + stats.aoRays) / raySeconds : 0;
        j["height_range"] = {heightMin, heightMax};
        if (o.udim) j["udim_tiles"] = tiles;
        j["outputs"] = outputs;
        if (o.json) {
            std::printf("%s\n", j.dump().c_str());
        } else {
            std::printf("baked %llu texels, %llu rays: %llu hits, %llu misses (%.2f%%)\n",
                        (unsigned long long)stats.coveredTexels, (unsigned long long)stats.rays,
                        (unsigned long long)stats.hits, (unsigned long long)stats.misses,
                        stats.rays ? 100.0 * double(stats.misses) / double(stats.rays) : 0.0);
            if (o.udim)
                std::printf("%zu UDIM tiles, %d to %d\n", tiles.size(), tiles.front(),
                            tiles.back());
            if (heightMax > heightMin)
                std::printf("height range %g .. %g mesh units\n", heightMin, heightMax);
            std::printf("seconds: load %.3f, bvh %.3f, rays %.3f, pad %.3f, write %.3f "
                        "(%.2f Mrays/s)\n",
                        loadSeconds, bvhSeconds, raySeconds, padSeconds, writeSeconds,
                        j["rays_per_second"].get<double>() * 1e-6);
        }
    };
    // The totals' verdict; nothing is committed before it.
    auto refuse = [&]() -> std::optional<Error> {
        if (stats.coveredTexels == 0)
            return inputError(o.low, o.udim ? "no texel of the target lies inside the low mesh's "
                                              "UV triangles in any UDIM tile"
                                            : "no texel of the target lies inside the low mesh's "
                                              "UV triangles (are its UVs inside [0,1]²? --udim "
                                              "bakes UDIM tiles)");
        if (stats.hits == 0 && !o.allowMisses) {
            Error e = inputError(o.high, "every ray missed the high mesh (nothing written; check "
                                         "--extrude, --max-front and --max-back, or pass "
                                         "--allow-misses)");
            e.code = ExitCode::kFailure;
            return e;
        }
        return std::nullopt;
    };

    auto writeMap = [&](const std::string& path, BakeMap map, Image& image, float lo, float hi,
                        std::vector<std::unique_ptr<AtomicFile>>& staged) -> Status {
        if (map == BakeMap::kNormal && o.y == "dx")
            for (size_t i = 0; i < image.pixelCount(); ++i)
                image.data()[3 * i + 1] = 1.0f - image.data()[3 * i + 1];
        ImageWriteOptions write;
        write.bits = map == BakeMap::kDisplacement ? 32 : o.bits;
        write.metadata["map"] = toString(map);
        if (map == BakeMap::kNormal) {
            write.metadata["green"] = o.y == "dx" ? "-y (DirectX)" : "+y (OpenGL)";
            write.metadata["tangent_space"] = "mikktspace, bitangent " + o.bitangent;
        }
        if (map == BakeMap::kHeight || map == BakeMap::kDisplacement) {
            write.metadata["height_min"] = fmt::format("{}", lo);
            write.metadata["height_max"] = fmt::format("{}", hi);
            write.metadata["units"] = map == BakeMap::kHeight ? "normalized to height_min .. "
                                                                "height_max mesh units"
                                                              : "mesh units";
        }
        if (write.bits == 8) image = ditheredTo8Bit(std::move(image), Dither::kOrdered);
        if (tiles.size() == 1) return writeImage(path, image, write); // atomic already
        // Several tiles: every file waits under its temporary name until all are written.
        staged.push_back(std::make_unique<AtomicFile>(path));
        return writeImage(staged.back()->temporaryPath().string(), image, write);
    };

    // Height maps of several UDIM tiles share one range: they wait for the last tile.
    struct PendingHeight {
        std::string path;
        Image image;
        std::vector<uint8_t> coverage;
        float lo, hi; // the tile's own range, which bakeMaps normalized it with
    };
    std::vector<PendingHeight> pendingHeights;
    std::vector<std::unique_ptr<AtomicFile>> staged;
    for (int tile : tiles) {
        options.udimTile = tile;
        BakeOutput baked = bakeMaps(*low, cage, *scene, options);
        raySeconds += clock.lap();
        stats.coveredTexels += baked.stats.coveredTexels;
        stats.rays += baked.stats.rays;
        stats.hits += baked.stats.hits;
        stats.misses += baked.stats.misses;
        stats.aoRays += baked.stats.aoRays;
        if (baked.stats.hits > 0) { // the shared range spans every tile's hits
            heightMin = heightSeen ? std::min(heightMin, baked.heightMinMeshUnits)
                                   : baked.heightMinMeshUnits;
            heightMax = heightSeen ? std::max(heightMax, baked.heightMaxMeshUnits)
                                   : baked.heightMaxMeshUnits;
            heightSeen = true;
        }
        if (tiles.size() == 1)
            if (std::optional<Error> e = refuse()) {
                summary();
                return reportError(*e);
            }

        // Each map pads from the bake's coverage; the last one may use it up.
        std::vector<size_t> padded;
        for (size_t m = 0; m < maps.size(); ++m)
            if (maps[m] != BakeMap::kMissMask) padded.push_back(m);
        for (size_t m = 0; m < maps.size(); ++m)
            if (maps[m] == BakeMap::kHeight && tiles.size() > 1) {
                pendingHeights.push_back(PendingHeight{
                    outputPath(o, maps[m], tile), std::move(baked.maps[m]),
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
                     padding, maps[m] == BakeMap::kNormal || maps[m] == BakeMap::kObjectNormal);
        }
        padSeconds += clock.lap();
        for (size_t m = 0; m < maps.size(); ++m) {
            if (maps[m] == BakeMap::kHeight && tiles.size() > 1) continue;
            MESO_TRY_CLI(writeMap(outputPath(o, maps[m], tile), maps[m], baked.maps[m],
                                  baked.heightMinMeshUnits, baked.heightMaxMeshUnits, staged));
        }
        writeSeconds += clock.lap();
    }
    if (tiles.size() > 1) {
        if (std::optional<Error> e = refuse()) {
            summary();
            return reportError(*e); // the staged files are removed
        }
        for (PendingHeight& h : pendingHeights) {
            // From the tile's range to the shared one (a tile without a range holds 0.5).
            float* values = h.image.data();
            for (size_t t = 0; t < h.coverage.size(); ++t) {
                if (!h.coverage[t]) continue;
                const float meshUnits = h.hi > h.lo ? h.lo + values[t] * (h.hi - h.lo) : h.lo;
                values[t] = heightMax > heightMin
                                ? (meshUnits - heightMin) / (heightMax - heightMin)
                                : 0.5f;
            }
            padImage(h.image, h.coverage, padding, false);
            MESO_TRY_CLI(writeMap(h.path, BakeMap::kHeight, h.image, heightMin, heightMax, staged));
        }
        for (const auto& file : staged) MESO_TRY_CLI(file->commit());
        writeSeconds += clock.lap();
    }
    if (stats.misses > 0)
        warn(fmt::format("{:.2f}% of the rays missed the high mesh (see --map misses)",
                         100.0 * double(stats.misses) / double(stats.rays)));
    if (!o.gltf.empty()) {
        GltfWriteOptions gltf;
        gltf.normalTexturePath = outputPath(o, BakeMap::kNormal);
        MESO_TRY_CLI(writeGltf(o.gltf, *low, gltf));
        writeSeconds += clock.lap();
    }
    summary();
    return 0;
}

} // namespace

RunCommand addBakeCommand(CLI::App& parent, const GlobalOptions&) {
    auto o = std::make_shared<BakeCommandOptions>();
    CLI::App* sub = parent.add_subcommand(
        "bake",
        "bake normal, height, displacement and AO maps of a high mesh into a low mesh's UVs");
    sub->add_option("--high", o->high, "the fine mesh whose detail is baked")->required();
    sub->add_option("--low", o->low, "the coarse mesh with UVs the maps belong to")->required();
    sub->add_option("-o,--output", o->output,
                    "output image (several maps: OUT's name + _<map> per map)")
        ->required();
    sub->add_option("--map", o->maps, "maps to bake, several allowed")
        ->check(
            CLI::IsMember({"normal", "object-normal", "height", "displacement", "ao", "misses"}))
        ->capture_default_str();
    sub->add_option("--size", o->size, "square target size in texels")->capture_default_str();
    sub->add_option("--width", o->width, "target width (overrides --size)");
    sub->add_option("--height", o->height, "target height (overrides --size)");
    sub->add_option("--samples", o->samples,
                    "stratified samples per texel (a square: 1, 4, 16, 64)")
        ->capture_default_str();
    sub->add_option("--cage", o->cage, "cage mesh with the low mesh's topology");
    sub->add_option("--extrude", o->extrude,
                    "cage distance along averaged normals, mesh units (default 1% of the low "
                    "mesh's diagonal)");
    sub->add_option("--max-front", o->maxFront,
                    "farthest hit outside the low surface, mesh units (default: the cage)");
    sub->add_option("--max-back", o->maxBack,
                    "farthest hit inside the low surface, mesh units (default: the cage distance)");
    sub->add_option("--padding", o->padding, "texels of padding around islands, or 'full'")
        ->capture_default_str();
    addChoice(*sub, "--y", o->y, {"gl", "dx"}, "green channel: +Y (OpenGL) or -Y (DirectX)");
    sub->add_option("--bits", o->bits, "8 (dithered), 16, or 32 (float, .exr/.tif)")
        ->check(CLI::IsMember({8, 16, 32}))
        ->capture_default_str();
    addChoice(*sub, "--bitangent", o->bitangent, {"per-pixel", "per-vertex"},
              "how the renderer rebuilds the bitangent");
    sub->add_option("--ao-rays", o->aoRays, "occlusion rays per sample")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    sub->add_option("--ao-distance", o->aoDistance,
                    "occluders within this distance count, mesh units (default 10% of the high "
                    "mesh's diagonal)");
    sub->add_option("--gltf", o->gltf,
                    "also write the low mesh (.gltf/.glb) with its tangents and the normal map");
    sub->add_flag("--json", o->json, "print a one-line JSON summary");
    sub->add_flag("--allow-misses", o->allowMisses, "exit 0 even when every ray misses");
    sub->add_flag("--udim", o->udim,
                  "bake every UDIM tile the UVs use (1001 + u + 10·v) into its own files: "
                  "OUT's name + .<tile>, or <UDIM> in OUT replaced");
    return [o] { return runBake(*o); };
}

} // namespace meso::cli
