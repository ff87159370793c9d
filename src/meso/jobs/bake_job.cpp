// runBakeJob, stage by stage: load (bake_inputs.h), ray scenes and reach, the baker's options,
// then per UDIM tile bake, pad and write (bake_writer.h), the heights several tiles share, the
// glTF, and the commit of every file at once.
#include <meso/jobs/bake_job.h>

#include <meso/bake/bake_groups.h>
#include <meso/bake/cage_distances.h>
#include <meso/bake/miss_report.h>
#include <meso/bake/padding.h>
#include <meso/bake/ray_scene.h>
#include <meso/core/text.h>
#include <meso/io/image/image_io.h>
#include <meso/io/mesh/mesh_io.h>
#include <meso/io/mesh/mesh_size.h>
#include <meso/jobs/bake_inputs.h>
#include <meso/jobs/bake_writer.h>
#include <meso/jobs/option_names.h>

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

// The memory the bake will need, stated before any mesh is read; an error where it exceeds the
// limit. A header that cannot be read leaves the estimate out (0): the reader then names the
// problem as it always has.
Result<uint64_t> checkMemory(const BakeJob& job);

// One bake, stage by stage; the members are what one stage hands the next.
class BakeRun {
public:
    BakeRun(const BakeJob& job, const RunBakeOptions& run)
        : mJob(job), mRun(run), mWidth(job.width > 0 ? job.width : job.size),
          mHeight(job.height > 0 ? job.height : job.size), mMaps(bakeJobMaps(job)),
          mFiles(bakeJobFiles(job)), mWriter(job, run, mResult) {}

    // The outputs, checked against the inputs; the low mesh, the high mesh (with its
    // attributes where the maps read them) and the cage.
    Status load(uint64_t estimatedPeakBytes);
    // The ray scene (one per bake group where there are groups) and each one's reach.
    Status buildScenes();
    // The baker's options and the maps' metadata.
    void configure();
    const std::vector<int>& tiles() const { return mLow.tiles; }
    // Bakes, pads and writes tile `tile`; a height map several tiles share waits.
    Status bakeTile(int tile);
    // The heights of several tiles in one range, padded and written.
    Status writeSharedHeights();
    // The glTF (where the job writes one), then every file takes its name.
    Status writeGltfAndCommit();
    // The result, its summary reported.
    BakeJobResult finish();

private:
    void warn(const std::string& message) const {
        if (mRun.warning) mRun.warning(message);
    }
    BakeReach reachOf(const std::string& name, float groupFront, float groupBack,
                      float groupExtrude, std::span<const uint8_t> lowTriangles,
                      const RayScene& highPart) const;
    void addTileStats(const BakeOutput& baked);
    void padMaps(BakeOutput& baked, int tile);
    Status writeTileFiles(BakeOutput& baked, int tile);
    // Why the misses happened (miss_report.h), once, where there were any.
    void explainMisses();
    void reportSummary();
    // The totals' verdict (no texel covered, every ray missed), the summary reported with it;
    // nothing is committed before it.
    Status verdict();

    const BakeJob& mJob;
    const RunBakeOptions& mRun;
    const int mWidth, mHeight;
    const std::vector<BakeMap> mMaps;
    const std::vector<BakeFile> mFiles;
    BakeJobResult mResult;
    BakeWriter mWriter;
    Stopwatch mClock;
    double mSeconds[5] = {}; // load, bvh, rays, pad, write

    LowMeshes mLow;
    Mesh mHigh; // moved into the ray scene where nothing else reads it
    std::optional<HighAttributes> mAttributes;
    CageCorners mCage;
    Bounds mHighBounds;
    std::optional<RayScene> mScene; // without bake groups
    std::vector<BakeGroup> mGroups;
    std::vector<RayScene> mGroupScenes;
    std::optional<LoadedImage> mSkewMask;
    BakeOptions mOptions;

    bool mHeightSeen = false;
    std::vector<uint32_t> mMissesPerTriangle; // every tile's
    std::vector<MissedSample> mMissedSamples;
    std::optional<MissReport> mMissReport;
    // Height maps of several UDIM tiles share one range: they wait for the last tile.
    struct PendingHeight {
        std::string path;
        int tile;
        Image image;
        std::vector<uint8_t> coverage;
        float lo, hi; // the tile's own range, which bakeMaps normalized it with
    };
    std::vector<PendingHeight> mPendingHeights;
};

Result<uint64_t> checkMemory(const BakeJob& job) {
    Result<BakeJobMemory> memory = estimateBakeJobMemory(job);
    if (!memory) return uint64_t(0);
    if (memory->limit && memory->estimate.peak() > memory->limit->bytes) {
        const std::string advice = bakeMemoryAdvice(memory->inputs, memory->limit->bytes);
        return failure(ErrorKind::kMissingFeature, job.high,
                       fmt::format("the bake needs about {} of memory at its peak and {} is "
                                   "available ({}); no mesh was loaded and nothing written{}",
                                   formatByteSize(memory->estimate.peak()),
                                   formatByteSize(memory->limit->bytes), memory->limit->source,
                                   advice.empty() ? "" : "; what would fit: " + advice));
    }
    return memory->estimate.peak();
}

Status BakeRun::load(uint64_t estimatedPeakBytes) {
    mResult.estimatedPeakBytes = estimatedPeakBytes;
    std::vector<std::string> inputs{mJob.high, mJob.low};
    if (!mJob.cage.empty()) inputs.push_back(mJob.cage);
    if (!mJob.skewMask.empty()) inputs.push_back(mJob.skewMask);
    // UDIM names need the UVs first.
    if (!mJob.udim && mRun.writeFiles) MESO_TRY(checkOutputs(outputsOf(mJob, {-1}), inputs));

    const int statsResolution = std::min(1024, std::max(mWidth, mHeight));
    Result<LowMeshes> low =
        loadLow(mJob, statsResolution, [this](const std::string& m) { warn(m); });
    if (!low) return low.error();
    mLow = std::move(*low);
    if (mJob.udim) mResult.udimTiles = mLow.tiles;
    mResult.outputs = outputsOf(mJob, mLow.tiles);
    if (mJob.udim && mRun.writeFiles) MESO_TRY(checkOutputs(mResult.outputs, inputs));
    Result<Mesh> high = readMesh(mJob.high);
    if (!high) return high.error();
    mHigh = std::move(*high);
    if (needsHighAttributes(mJob, mMaps, mHigh)) {
        Result<HighAttributes> loaded =
            loadHighAttributes(mJob, mHigh, mMaps, [this](const std::string& m) { warn(m); });
        if (!loaded) return loaded.error();
        mAttributes.emplace(std::move(*loaded));
    }
    Result<CageCorners> cage = buildCage(mJob, mLow.read);
    if (!cage) return cage.error();
    mCage = std::move(*cage);
    mSeconds[0] = mClock.lap();
    return {};
}

// The reach: a flag given wins, then --extrude, then what the meshes measure (per group). A
// cage mesh keeps its own distances.
BakeReach BakeRun::reachOf(const std::string& name, float groupFront, float groupBack,
                           float groupExtrude, std::span<const uint8_t> lowTriangles,
                           const RayScene& highPart) const {
    BakeReach r;
    r.group = name;
    const float extrude = groupExtrude >= 0 ? groupExtrude : mJob.extrude;
    r.frontMeshUnits = groupFront >= 0 ? groupFront : mJob.maxFront >= 0 ? mJob.maxFront : extrude;
    r.backMeshUnits = groupBack >= 0 ? groupBack : mJob.maxBack >= 0 ? mJob.maxBack : extrude;
    if (mJob.cage.empty() && (r.frontMeshUnits < 0 || r.backMeshUnits < 0)) {
        const CageDistances m =
            measureCageDistances(mLow.tangent, lowTriangles, highPart.mesh(), highPart.indexRows());
        if (r.frontMeshUnits < 0) r.frontMeshUnits = m.frontMeshUnits;
        if (r.backMeshUnits < 0) r.backMeshUnits = m.backMeshUnits;
        r.measured = true;
    }
    return r;
}

Status BakeRun::buildScenes() {
    mHighBounds = computeBounds(mHigh);
    // --match none: one scene of the whole high mesh; name or listed groups: one per group.
    RaySceneOptions sceneOptions;
    sceneOptions.ignoreBackfaces = mJob.ignoreBackfaces;
    const auto warning = [this](const std::string& m) { warn(m); };
    if (mJob.match == BakeMatch::kName || !mJob.groups.empty()) {
        Result<std::vector<BakeGroup>> matched =
            mJob.groups.empty()
                ? matchPartsByName(mLow.tangent, mHigh, mJob.low, mJob.high, warning)
                : explicitGroups(mLow.tangent, mHigh, *bakeGroupSpecs(mJob), mJob.low, mJob.high,
                                 warning);
        if (!matched) return matched.error();
        mGroups = std::move(*matched);
        // The groups' scenes share one copy of the high, moved in where no attribute needs it.
        Mesh geometry;
        if (mAttributes) {
            geometry.positions = mHigh.positions;
            geometry.normals = mHigh.normals;
            geometry.indices = mHigh.indices;
        } else {
            geometry = std::move(mHigh);
            mHigh = Mesh();
        }
        Result<std::vector<RayScene>> scenes =
            buildGroupScenes(std::move(geometry), mGroups, mJob.high, sceneOptions);
        if (!scenes) return scenes.error();
        mGroupScenes = std::move(*scenes);
    } else {
        // Nothing but the scene reads the high mesh: it moves into the scene, held once.
        Result<RayScene> scene = mAttributes
                                     ? RayScene::build(mHigh, mJob.high, sceneOptions)
                                     : RayScene::build(std::move(mHigh), mJob.high, sceneOptions);
        if (!scene) return scene.error();
        mScene.emplace(std::move(*scene));
    }
    if (mScene) // the scene holds the high now (it was moved in where no attribute needs it)
        mResult.reach.push_back(reachOf("", -1, -1, -1, {}, *mScene));
    else if (mJob.cage.empty())
        for (size_t i = 0; i < mGroups.size(); ++i) {
            BakeGroup& g = mGroups[i];
            mResult.reach.push_back(
                reachOf(g.name, g.maxFront, g.maxBack, g.extrude, g.lowTriangles, mGroupScenes[i]));
            g.maxFront = mResult.reach.back().frontMeshUnits;
            g.maxBack = mResult.reach.back().backMeshUnits;
            g.extrude = -1; // the reach is set: the shared cage gives the directions
        }
    else
        for (const BakeGroup& g : mGroups)
            mResult.reach.push_back(BakeReach{g.name, g.maxFront >= 0 ? g.maxFront : mJob.maxFront,
                                              g.maxBack >= 0 ? g.maxBack : mJob.maxBack, false});
    if (!mJob.skewMask.empty()) {
        Result<LoadedImage> mask = readImage(mJob.skewMask);
        if (!mask) return mask.error();
        mSkewMask.emplace(std::move(*mask));
    }
    mSeconds[1] = mClock.lap();
    return {};
}

void BakeRun::configure() {
    BakeOptions& o = mOptions;
    o.maxFrontMeshUnits = mScene ? mResult.reach[0].frontMeshUnits : mJob.maxFront;
    o.maxBackMeshUnits = mScene ? mResult.reach[0].backMeshUnits : mJob.maxBack;
    // A cage mesh sets the directions itself unless asked otherwise.
    o.rays = !mJob.cage.empty() && mJob.rays == RayMode::kAuto ? RayMode::kAveraged : mJob.rays;
    o.skewMask = mSkewMask ? &mSkewMask->image : nullptr;
    o.width = mWidth, o.height = mHeight;
    o.samplesPerTexel = mJob.samples;
    o.maps = mMaps;
    o.bitangent = mJob.bitangent;
    o.aoRays = mJob.aoRays;
    const float highDiagonal = glm::length(mHighBounds.extent());
    o.aoDistanceMeshUnits = mJob.aoDistance > 0 ? mJob.aoDistance : 0.1f * highDiagonal;
    o.curvatureScaleMeshUnits =
        mJob.curvatureScale > 0 ? mJob.curvatureScale : 0.01f * highDiagonal;
    o.thicknessDistanceMeshUnits =
        mJob.thicknessDistance > 0 ? mJob.thicknessDistance : 0.1f * highDiagonal;
    o.bentNormalObjectSpace = mJob.space == MapSpace::kObject;
    o.attributes = mAttributes ? &*mAttributes : nullptr;

    std::map<BakeMap, std::map<std::string, std::string>> metadata;
    const auto wants = [&](BakeMap m) {
        return std::find(mMaps.begin(), mMaps.end(), m) != mMaps.end();
    };
    if (wants(BakeMap::kCurvature))
        metadata[BakeMap::kCurvature]["curvature_scale"] =
            fmt::format("{}", o.curvatureScaleMeshUnits);
    if (wants(BakeMap::kThickness))
        metadata[BakeMap::kThickness]["thickness_distance"] =
            fmt::format("{}", o.thicknessDistanceMeshUnits);
    if (wants(BakeMap::kPosition)) {
        const Bounds b = mAttributes ? mAttributes->bounds : mHighBounds;
        metadata[BakeMap::kPosition]["position_min"] =
            fmt::format("{} {} {}", b.min.x, b.min.y, b.min.z);
        metadata[BakeMap::kPosition]["position_max"] =
            fmt::format("{} {} {}", b.max.x, b.max.y, b.max.z);
    }
    mWriter.setMapMetadata(std::move(metadata));
}

void BakeRun::addTileStats(const BakeOutput& baked) {
    BakeStats& stats = mResult.stats;
    stats.coveredTexels += baked.stats.coveredTexels;
    stats.rays += baked.stats.rays;
    stats.hits += baked.stats.hits;
    stats.misses += baked.stats.misses;
    stats.aoRays += baked.stats.aoRays;
    stats.thicknessRays += baked.stats.thicknessRays;
    if (!baked.missesPerTriangle.empty()) {
        mMissesPerTriangle.resize(baked.missesPerTriangle.size(), 0);
        for (size_t t = 0; t < mMissesPerTriangle.size(); ++t)
            mMissesPerTriangle[t] += baked.missesPerTriangle[t];
        mMissedSamples.insert(mMissedSamples.end(), baked.missedSamples.begin(),
                              baked.missedSamples.end());
    }
    if (baked.stats.hits > 0) { // the shared range spans every tile's hits
        mResult.heightMinMeshUnits =
            mHeightSeen ? std::min(mResult.heightMinMeshUnits, baked.heightMinMeshUnits)
                        : baked.heightMinMeshUnits;
        mResult.heightMaxMeshUnits =
            mHeightSeen ? std::max(mResult.heightMaxMeshUnits, baked.heightMaxMeshUnits)
                        : baked.heightMaxMeshUnits;
        mHeightSeen = true;
    }
}

// Each map pads from the bake's coverage (the last one may use it up); a height map that
// several tiles share waits unpadded.
void BakeRun::padMaps(BakeOutput& baked, int tile) {
    const bool shareHeightRange = mLow.tiles.size() > 1;
    std::vector<size_t> padded;
    for (size_t m = 0; m < mMaps.size(); ++m)
        if (mMaps[m] != BakeMap::kMissMask) padded.push_back(m);
    for (size_t m = 0; m < mMaps.size(); ++m)
        if (mMaps[m] == BakeMap::kHeight && shareHeightRange) {
            mPendingHeights.push_back(
                PendingHeight{bakeOutputPath(mJob, mMaps[m], tile), tile, std::move(baked.maps[m]),
                              std::vector<uint8_t>(baked.coverage.begin(), baked.coverage.end()),
                              baked.heightMinMeshUnits, baked.heightMaxMeshUnits});
            std::erase(padded, m);
        }
    for (size_t m : padded) {
        std::vector<uint8_t> copy;
        if (m != padded.back()) copy.assign(baked.coverage.begin(), baked.coverage.end());
        padImage(baked.maps[m],
                 m != padded.back() ? std::span<uint8_t>(copy) : std::span<uint8_t>(baked.coverage),
                 mJob.padding, bakeMapRow(mMaps[m]).pad);
    }
}

Status BakeRun::writeTileFiles(BakeOutput& baked, int tile) {
    const bool shareHeightRange = mLow.tiles.size() > 1;
    const auto indexOf = [&](BakeMap map) {
        return size_t(std::find(mMaps.begin(), mMaps.end(), map) - mMaps.begin());
    };
    // Packed files first: writing a map quantizes its image in place.
    const auto imageOf = [&](BakeMap map) -> const Image& { return baked.maps[indexOf(map)]; };
    for (const BakeFile& f : mFiles) {
        if (f.map) continue;
        Image packed = composePackedImage(f.pack, mWidth, mHeight, imageOf);
        MESO_TRY(mWriter.writePacked(bakeTilePath(f.path, tile), f.pack, tile, packed));
    }
    // Maps baked only for packs: kept for the caller where asked (Python's bake).
    if (mRun.keepImages)
        for (size_t m = 0; m < mMaps.size(); ++m)
            if (std::none_of(mFiles.begin(), mFiles.end(),
                             [&](const BakeFile& f) { return f.map == mMaps[m]; }))
                mResult.images.push_back({mMaps[m], tile, {}, baked.maps[m], {}});
    for (const BakeFile& f : mFiles) {
        if (!f.map || (*f.map == BakeMap::kHeight && shareHeightRange)) continue;
        const size_t m = indexOf(*f.map);
        MESO_TRY(mWriter.write(bakeTilePath(f.path, tile), mMaps[m], tile, baked.maps[m],
                               baked.heightMinMeshUnits, baked.heightMaxMeshUnits));
    }
    return {};
}

Status BakeRun::bakeTile(int tile) {
    mOptions.udimTile = tile;
    BakeOutput baked = mScene
                           ? bakeMaps(mLow.tangent, mCage, *mScene, mOptions)
                           : bakeGroupedMaps(mLow.tangent, mCage, mGroups, mGroupScenes, mOptions);
    mSeconds[2] += mClock.lap();
    addTileStats(baked);
    if (mLow.tiles.size() == 1) MESO_TRY(verdict());
    padMaps(baked, tile);
    mSeconds[3] += mClock.lap();
    MESO_TRY(writeTileFiles(baked, tile));
    mSeconds[4] += mClock.lap();
    return {};
}

Status BakeRun::writeSharedHeights() {
    if (mLow.tiles.size() <= 1) return {};
    MESO_TRY(verdict()); // the staged files are removed on a refusal
    const float lo = mResult.heightMinMeshUnits, hi = mResult.heightMaxMeshUnits;
    for (PendingHeight& h : mPendingHeights) {
        // From the tile's range to the shared one (a tile without a range holds 0.5).
        float* values = h.image.data();
        for (size_t t = 0; t < h.coverage.size(); ++t) {
            if (!h.coverage[t]) continue;
            const float meshUnits = h.hi > h.lo ? h.lo + values[t] * (h.hi - h.lo) : h.lo;
            values[t] = hi > lo ? (meshUnits - lo) / (hi - lo) : 0.5f;
        }
        padImage(h.image, h.coverage, mJob.padding, PadBlend::kMean);
        MESO_TRY(mWriter.write(h.path, BakeMap::kHeight, h.tile, h.image, lo, hi));
    }
    mSeconds[4] += mClock.lap();
    return {};
}

Status BakeRun::writeGltfAndCommit() {
    if (!mRun.writeFiles) return {};
    if (const std::string gltf = bakeJobGltfPath(mJob); !gltf.empty()) {
        MESO_TRY(mWriter.writeGltf(gltf, mLow.tangent, mAttributes ? mAttributes->mesh : nullptr));
        mSeconds[4] += mClock.lap();
    }
    // Every file of the bake is whole: only now do they take their names.
    return mWriter.commit();
}

void BakeRun::explainMisses() {
    if (mMissReport || mResult.stats.misses == 0) return;
    std::vector<MissScene> scenes;
    if (mScene)
        scenes.push_back({&*mScene, mOptions.maxFrontMeshUnits, mOptions.maxBackMeshUnits,
                          rayDirectionsOf(mLow.tangent, mCage, mOptions)});
    else
        for (size_t g = 0; g < mGroups.size(); ++g) {
            BakeOptions group = mOptions;
            if (mGroups[g].maxFront >= 0) group.maxFrontMeshUnits = mGroups[g].maxFront;
            if (mGroups[g].maxBack >= 0) group.maxBackMeshUnits = mGroups[g].maxBack;
            scenes.push_back({&mGroupScenes[g], group.maxFrontMeshUnits, group.maxBackMeshUnits,
                              rayDirectionsOf(mLow.tangent, mCage, group)});
        }
    mMissReport = meso::explainMisses(mLow.tangent, mCage, mMissesPerTriangle, mMissedSamples,
                                      scenes, mOptions.uvSet, mJob.udim);
    warn(missWarning(*mMissReport, mResult.stats.rays));
}

void BakeRun::reportSummary() {
    explainMisses();
    mResult.summary = summaryJson(mResult, mSeconds, mJob.udim, toString(mOptions.rays));
    if (mMissReport) mResult.summary["miss_report"] = missReportJson(*mMissReport);
    if (mRun.summary) mRun.summary(mResult.summary);
}

Status BakeRun::verdict() {
    std::optional<Error> refusal;
    if (mResult.stats.coveredTexels == 0)
        refusal = inputError(mJob.low, mJob.udim ? "no texel of the target lies inside the low "
                                                   "mesh's UV triangles in any UDIM tile"
                                                 : "no texel of the target lies inside the low "
                                                   "mesh's UV triangles (are its UVs inside "
                                                   "[0,1]²? --udim bakes UDIM tiles)");
    else if (mResult.stats.hits == 0 && !mJob.allowMisses)
        refusal = failure(ErrorKind::kFailure, mJob.high,
                          "every ray missed the high mesh (nothing written; check --extrude, "
                          "--max-front and --max-back, or pass --allow-misses)");
    if (!refusal) return {};
    reportSummary();
    return *refusal;
}

BakeJobResult BakeRun::finish() {
    if (!mRun.writeFiles) mResult.outputs.clear();
    reportSummary();
    return std::move(mResult);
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
        job.match == BakeMatch::kName || !job.groups.empty() || readsHighBeyondTriangles(in.maps);
    memory.estimate = estimateBakeMemory(in);
    if (job.memoryLimit)
        memory.limit = MemoryLimit{*job.memoryLimit, "--memory-limit"};
    else
        memory.limit = availableMemory();
    return memory;
}

Result<BakeJobResult> runBakeJob(const BakeJob& job, const RunBakeOptions& run) {
    MESO_TRY(validateBakeJob(job));
    Result<uint64_t> estimated = checkMemory(job);
    if (!estimated) return estimated.error();
    BakeRun bake(job, run);
    MESO_TRY(bake.load(*estimated));
    MESO_TRY(bake.buildScenes());
    bake.configure();
    for (int tile : bake.tiles()) MESO_TRY(bake.bakeTile(tile));
    MESO_TRY(bake.writeSharedHeights());
    MESO_TRY(bake.writeGltfAndCommit());
    return bake.finish();
}

} // namespace meso
