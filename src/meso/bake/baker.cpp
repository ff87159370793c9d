// The baker's ray stage. Method: ray-cast transfer, Cignoni et al. 1999 (per texel: the low
// triangle, position and normal, a ray along the normal in both directions to the fine mesh, the
// hit's normal expressed in the low surface's tangent frame), with the cage of xNormal/Blender
// so that hard edges do not split the projection, and the decoding frame of MikkTSpace
// (Mikkelsen, "Simulation of Wrinkled Surfaces Revisited", 2008): the tangent-space normal is
// the exact inverse of what a renderer rebuilds from the interpolated, unnormalized N, T and w
// (frame.h), not an orthonormalized approximation. Ambient occlusion uses cosine-weighted
// hemisphere rays (Malley's method: uniform disk points projected up, Pharr, Jakob, Humphreys,
// "Physically Based Rendering", 4th ed., §A.5.3) with stratified, hashed jitter.
#include <meso/bake/baker.h>

#include <meso/bake/low_surface.h>
#include <meso/bake/packet_rays.h>
#include <meso/bake/packet_shading.h>
#include <meso/bake/ray_directions.h>
#include <meso/bake/secondary_rays.h>
#include <meso/bake/texel_sampler.h>
#include <meso/bake/udim_tiles.h>
#include <meso/core/check.h>
#include <meso/core/parallel.h>
#include <meso/core/progress.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>

namespace meso {

namespace {

// Missed samples kept per tile for the miss report: the first ones, then every 16th.
constexpr size_t kKeptMissesPerTile = 32, kMissStride = 16;

// Where a packet's tangent-space normals go: one array per component.
struct TangentLanes {
    float *x, *y, *z;
};

// Builds the rays of samples [0, count) (count <= 16) into `packet` and traces them. Per sample:
// hit[i] is 1 where the ray hit, height[i] its signed height front - t (0 on a miss), and a
// non-null `hits` receives the hit itself (for the maps that shade it sample by sample). A
// non-null `tangents` receives each hit's tangent-space normal (0 on a miss), shaded
// lane-parallel (packet_shading.h), as structure of arrays. Inactive lanes repeat sample 0, so
// Embree never reads uninitialized lanes.
void castPacket(const LowSurface& surface, const RayDirections& directions, const RayScene& high,
                const BakeOptions& options, const TexelSample* samples, int count, uint8_t* hit,
                float* height, BakeHit* hits, TangentLanes* tangents) {
    alignas(64) RayPacket16 packet;
    alignas(64) int32_t valid[16];
    alignas(64) float fronts[16], cosines[16];
    setupPacketRays(surface, directions, samples, count, options.maxFrontMeshUnits,
                    options.maxBackMeshUnits, packet, fronts, cosines, valid);
    high.intersect16(packet, valid);
    for (int i = 0; i < count; ++i) {
        const bool h = packet.hit(i);
        hit[i] = uint8_t(h);
        // The depth along the low surface's normal (ray_directions.h).
        height[i] = h ? fronts[i] - packet.tFar[i] * cosines[i] : 0.0f;
    }
    if (hits)
        for (int i = 0; i < count; ++i) hits[i] = packet.hitOf(i);
    if (tangents)
        shadeTangentNormals(surface, high, packet, samples, count, options.bitangent, tangents->x,
                            tangents->y, tangents->z);
}

// `v` turned by the rotation that takes unit `from` to unit `to` (Rodrigues' formula with the
// unnormalized axis from × to); `v` itself where the two are opposite.
glm::vec3 rotatedLike(glm::vec3 v, glm::vec3 from, glm::vec3 to) {
    const glm::vec3 axis = glm::cross(from, to);
    const float c = glm::dot(from, to);
    if (!(c > -0.9999f)) return v;
    return v * c + glm::cross(axis, v) + axis * (glm::dot(axis, v) / (1.0f + c));
}

glm::vec3 safeNormalize(glm::vec3 v, glm::vec3 fallback) {
    const float length = glm::length(v);
    return length > 0 && std::isfinite(length) ? v * (1.0f / length) : fallback;
}

void checkInputs(const Mesh& low, const CageCorners& cage, const BakeOptions& options) {
    MESO_CHECK(low.hasNormals() && low.hasTangents(), "the low mesh needs normals and tangents");
    MESO_CHECK(options.uvSet >= 0 && options.uvSet < int(low.uvSets.size()), "no such UV set");
    MESO_CHECK(options.udimTile < 0 || (options.udimTile >= 1001 && options.udimTile <= 2000),
               "UDIM tiles are 1001 to 2000");
    MESO_CHECK(options.lowTriangles.empty() || options.lowTriangles.size() == low.triangleCount(),
               "the triangle mask needs one flag per low triangle");
    MESO_CHECK(options.attributes ||
                   std::none_of(options.maps.begin(), options.maps.end(), readsHighAttributes),
               "these maps need the high attributes");
    MESO_CHECK(std::find(options.maps.begin(), options.maps.end(), BakeMap::kCurvature) ==
                       options.maps.end() ||
                   options.attributes->meanCurvature.size() ==
                       options.attributes->mesh->vertexCount(),
               "curvature maps need the attributes made with curvature");
    MESO_CHECK(cage.positions.size() == low.indices.size() &&
                   cage.smoothNormals.size() == low.indices.size(),
               "the cage needs one entry per corner");
}

} // namespace

BakeOutput emptyBakeOutput(const BakeOptions& options) {
    BakeOutput out;
    out.coverage.resize(size_t(options.width) * size_t(options.height)); // zero, nothing written
    for (BakeMap map : options.maps)
        out.maps.emplace_back(options.width, options.height, channelCount(map));
    return out;
}

BakeHeights emptyBakeHeights(const BakeOptions& options) {
    const bool wantHeight = std::find(options.maps.begin(), options.maps.end(), BakeMap::kHeight) !=
                                options.maps.end() ||
                            std::find(options.maps.begin(), options.maps.end(),
                                      BakeMap::kDisplacement) != options.maps.end();
    return BakeHeights(wantHeight ? size_t(options.width) * size_t(options.height) : 0);
}

void normalizeBakedHeights(BakeOutput& out, const BakeHeights& heights,
                           const BakeOptions& options) {
    // Height range over texels with at least one hit; normalize the height map with it.
    float lo = 0, hi = 0;
    bool first = true;
    for (size_t t = 0; t < heights.size(); ++t)
        if (out.coverage[t] == 2) {
            lo = first ? heights[t] : std::min(lo, heights[t]);
            hi = first ? heights[t] : std::max(hi, heights[t]);
            first = false;
        }
    out.heightMinMeshUnits = lo;
    out.heightMaxMeshUnits = hi;
    for (size_t m = 0; m < options.maps.size(); ++m) {
        if (options.maps[m] != BakeMap::kHeight) continue;
        float* values = out.maps[m].data();
        for (size_t t = 0; t < heights.size(); ++t)
            if (out.coverage[t]) values[t] = hi > lo ? (heights[t] - lo) / (hi - lo) : 0.5f;
    }
}

BakeOutput bakeMaps(const Mesh& low, const CageCorners& cage, const RayScene& high,
                    const BakeOptions& options) {
    BakeOutput out = emptyBakeOutput(options);
    BakeHeights heights = emptyBakeHeights(options);
    bakeMapsInto(low, cage, high, options, out, heights);
    normalizeBakedHeights(out, heights, options);
    return out;
}

namespace {

// Which maps a bake makes, and what their texels need of each sample.
struct MapNeeds {
    bool height, ao, bent, thickness, tangent, object, curvature, position, vertexColor;
    bool materialId, partId;
    unsigned materialChannels; // MaterialChannel flags (high_attributes.h)
    bool texturedNormals;      // the high's normal textures turn the hit's normal
    bool attributes;           // some map reads HighAttributes at the hit
    bool packetTangents;       // tangent normals shaded lane-parallel (packet_shading.h)
    bool hits;                 // BakeHit records, for the maps shaded sample by sample

    explicit MapNeeds(const BakeOptions& options) {
        const auto wants = [&](BakeMap m) {
            return std::find(options.maps.begin(), options.maps.end(), m) != options.maps.end();
        };
        height = wants(BakeMap::kHeight) || wants(BakeMap::kDisplacement);
        ao = wants(BakeMap::kAmbientOcclusion), bent = wants(BakeMap::kBentNormal);
        thickness = wants(BakeMap::kThickness);
        tangent = wants(BakeMap::kNormal), object = wants(BakeMap::kObjectNormal);
        curvature = wants(BakeMap::kCurvature), position = wants(BakeMap::kPosition);
        vertexColor = wants(BakeMap::kVertexColor);
        materialId = wants(BakeMap::kMaterialId), partId = wants(BakeMap::kPartId);
        materialChannels = (wants(BakeMap::kBaseColor) ? kChannelBaseColor : 0u) |
                           (wants(BakeMap::kOpacity) ? kChannelOpacity : 0u) |
                           (wants(BakeMap::kRoughness) ? kChannelRoughness : 0u) |
                           (wants(BakeMap::kMetallic) ? kChannelMetallic : 0u) |
                           (wants(BakeMap::kEmissive) ? kChannelEmissive : 0u) |
                           (wants(BakeMap::kOcclusion) ? kChannelOcclusion : 0u);
        texturedNormals = options.attributes && options.attributes->hasNormalTextures() &&
                          (tangent || object || bent);
        attributes = position || texturedNormals ||
                     std::any_of(options.maps.begin(), options.maps.end(), readsHighAttributes);
        // The object-space map needs each hit's unit normal, a textured normal the hit's
        // material: those paths shade sample by sample.
        packetTangents = tangent && !object && !texturedNormals;
        hits = object || ao || bent || thickness || attributes || (tangent && !packetTangents);
    }
};

// One tile's samples and what tracing them gave; a thread's scratch, reused tile after tile.
struct TracedTile {
    std::vector<TexelSample> samples;
    std::vector<uint8_t> hit;
    std::vector<float> height;                   // depth along the low's normal (0 on a miss)
    std::vector<BakeHit> hits;                   // where MapNeeds::hits
    std::vector<float> tx, ty, tz;               // packet-shaded tangent normals
    std::vector<glm::vec3> materialIds, partIds; // one texel's, for the most common
};

// The id of a texel whose samples disagree: the most common one, the first seen on ties.
glm::vec3 mostCommon(const std::vector<glm::vec3>& colors) {
    size_t best = 0;
    int bestVotes = 0;
    for (size_t i = 0; i < colors.size(); ++i) {
        int votes = 0;
        for (const glm::vec3& c : colors) votes += c == colors[i];
        if (votes > bestVotes) best = i, bestVotes = votes;
    }
    return colors.empty() ? glm::vec3(0.0f) : colors[best];
}

// A texel's sums over its samples' hits, before they become its values.
struct SampleSums {
    glm::vec3 tangent{0.0f}, object{0.0f}, bent{0.0f}, position{0.0f}, vertexColor{0.0f};
    glm::vec3 baseColor{0.0f}, emissive{0.0f};
    float height = 0, ao = 0, curvature = 0, thickness = 0;
    float roughness = 0, metallic = 0, opacity = 0, occlusion = 0;
    int hitCount = 0;
};

// bakeMapsInto in its stages: rasterize (the constructor and sampleTile), trace (one tile's
// packets), shade (a texel's samples into its values) and encode (values into every map).
class TileBaker {
public:
    TileBaker(const Mesh& low, const CageCorners& cage, const RayScene& high,
              const BakeOptions& options, BakeOutput& out, BakeHeights& heights)
        : mLow(low), mHigh(high), mOptions(options), mOut(out), mHeights(heights), mNeeds(options),
          mRaster(bakeCornerUvs(low, options.uvSet, options.udimTile, options.lowTriangles),
                  options.width, options.height, options.samplesPerTexel),
          mSamples(mRaster.samplesPerTexel()), mSurface(low, cage),
          mDirections(rayDirectionsOf(low, cage, options)),
          // AO rays leave the hit this far along its face normal, past rounding of the hit.
          mOcclusionRays{options.aoRays, options.aoDistanceMeshUnits, aoOffset(high)},
          mThicknessRays{options.aoRays, options.thicknessDistanceMeshUnits, aoOffset(high)},
          mScales{options.curvatureScaleMeshUnits, options.thicknessDistanceMeshUnits},
          mAttributes(options.attributes),
          mPositionBounds(options.attributes ? options.attributes->bounds : high.bounds()),
          mTileStats(mRaster.tileCount()), mTileMisses(mRaster.tileCount()) {
        MESO_CHECK(out.maps.size() == options.maps.size() &&
                       out.coverage.size() == size_t(options.width) * size_t(options.height) &&
                       heights.size() == (mNeeds.height ? out.coverage.size() : 0),
                   "bakeMapsInto takes emptyBakeOutput's and emptyBakeHeights' arrays");
        // A flat side of the bounds maps to 0.
        for (int c = 0; c < 3; ++c)
            if (mPositionBounds.extent()[c] > 0)
                mPositionScale[c] = 1.0f / mPositionBounds.extent()[c];
        for (size_t m = 0; m < options.maps.size(); ++m)
            mTargets.push_back({options.maps[m], out.maps[m].data(), out.maps[m].channels()});
    }

    // Every tile, in parallel; then the misses and the stats in tile order.
    void bake() {
        Progress progress("baking", mRaster.tileCount(), "tiles");
        parallelFor(mRaster.tileCount(), 1, [&](size_t begin, size_t end) {
            thread_local TracedTile traced; // contents never carry over from tile to tile
            for (size_t tile = begin; tile < end; ++tile) {
                trace(tile, traced);
                recordMisses(tile, traced);
                // One sample per texel and only per-packet results: written straight from them.
                mTileStats[tile] = mSamples == 1 && !mNeeds.hits ? encodeSingleSamples(traced)
                                                                 : shadeAndEncode(traced);
                progress.advance(1);
            }
        });
        progress.finish();
        finish();
    }

private:
    struct MapTarget {
        BakeMap kind;
        float* data;
        int channels;
    };

    static float aoOffset(const RayScene& high) {
        return 1e-5f * glm::length(high.bounds().extent());
    }

    // Trace: the tile's samples as packets of 16 rays.
    void trace(size_t tile, TracedTile& t) const {
        mRaster.sampleTile(tile, t.samples);
        const size_t n = t.samples.size();
        t.hit.resize(n), t.height.resize(n);
        t.hits.resize(mNeeds.hits ? n : 0);
        const bool packet = mNeeds.packetTangents;
        for (auto* lanes : {&t.tx, &t.ty, &t.tz}) lanes->resize(packet ? n : 0);
        for (size_t i = 0; i < n; i += 16) {
            TangentLanes lanes{packet ? &t.tx[i] : nullptr, packet ? &t.ty[i] : nullptr,
                               packet ? &t.tz[i] : nullptr};
            castPacket(mSurface, mDirections, mHigh, mOptions, &t.samples[i],
                       int(std::min<size_t>(16, n - i)), &t.hit[i], &t.height[i],
                       mNeeds.hits ? &t.hits[i] : nullptr, packet ? &lanes : nullptr);
        }
    }

    // Misses for the miss report: counts per low triangle (atomic: sums do not depend on the
    // order) and a subset of the tile's missed samples fixed by their place in it.
    void recordMisses(size_t tile, const TracedTile& t) {
        for (size_t i = 0, missed = 0; i < t.samples.size(); ++i) {
            if (t.hit[i]) continue;
            std::call_once(mMissesSeen, [&] {
                mTriangleMisses.reset(new std::atomic<uint32_t>[mLow.triangleCount()]());
            });
            mTriangleMisses[t.samples[i].triangle].fetch_add(1, std::memory_order_relaxed);
            if (missed < kKeptMissesPerTile || missed % kMissStride == 0)
                mTileMisses[tile].push_back(t.samples[i]);
            ++missed;
        }
    }

    size_t texelOf(const TexelSample& s) const {
        return size_t(s.y) * size_t(mOptions.width) + size_t(s.x);
    }

    // Shade and encode for one sample per texel and only normal, height, displacement and
    // miss maps: each texel straight from its packet's results.
    BakeStats encodeSingleSamples(const TracedTile& t) {
        BakeStats stats;
        const size_t n = t.samples.size();
        uint64_t hitCount = 0;
        for (size_t i = 0; i < n; ++i) {
            const size_t texel = texelOf(t.samples[i]);
            const bool hit = t.hit[i] != 0;
            hitCount += hit;
            if (mOut.coverage[texel]) continue; // an earlier scene's (bake groups)
            mOut.coverage[texel] = uint8_t(1 + hit);
            const glm::vec3 tangentNormal = hit && mNeeds.packetTangents
                                                ? glm::vec3(t.tx[i], t.ty[i], t.tz[i])
                                                : glm::vec3(0, 0, 1);
            if (mNeeds.height) mHeights[texel] = t.height[i];
            for (const MapTarget& target : mTargets) {
                float* px = target.data + texel * size_t(target.channels);
                if (target.kind == BakeMap::kNormal)
                    for (int c = 0; c < 3; ++c) px[c] = 0.5f * tangentNormal[c] + 0.5f;
                else if (target.kind == BakeMap::kMissMask)
                    px[0] = hit ? 0.0f : 1.0f;
                else // height, displacement
                    px[0] = t.height[i];
            }
        }
        stats.rays = stats.coveredTexels = n;
        stats.hits = hitCount;
        stats.misses = n - hitCount;
        return stats;
    }

    // Shade and encode every texel of a traced tile.
    BakeStats shadeAndEncode(TracedTile& t) {
        BakeStats stats; // counted locally: neighbouring tiles' records share cache lines
        for (size_t first = 0; first < t.samples.size(); first += size_t(mSamples)) {
            const SampleSums sums = sumSamples(t, first, stats);
            stats.rays += uint64_t(mSamples);
            stats.hits += uint64_t(sums.hitCount);
            stats.misses += uint64_t(mSamples - sums.hitCount);
            ++stats.coveredTexels;
            const size_t texel = texelOf(t.samples[first]);
            if (mOut.coverage[texel]) continue; // an earlier scene's (bake groups)
            mOut.coverage[texel] = sums.hitCount > 0 ? 2 : 1;
            encode(texel, shade(t, first, sums));
        }
        return stats;
    }

    // Shade, part 1: the sums over the samples [first, first + samples) of a texel.
    SampleSums sumSamples(TracedTile& t, size_t first, BakeStats& stats) const {
        SampleSums sums;
        t.materialIds.clear(), t.partIds.clear();
        const size_t last = first + size_t(mSamples);
        // Misses add zeros (height and tangent), which changes no sum.
        for (size_t i = first; i < last; ++i) sums.hitCount += t.hit[i];
        for (size_t i = first; i < last; ++i) sums.height += t.height[i];
        if (mNeeds.packetTangents)
            for (size_t i = first; i < last; ++i)
                sums.tangent += glm::vec3(t.tx[i], t.ty[i], t.tz[i]);
        if (!mNeeds.hits) return sums;
        const size_t texel = texelOf(t.samples[first]);
        for (size_t i = first; i < last; ++i)
            if (t.hit[i])
                addHit(t, i, hash32(uint32_t(texel) * 0x9e3779b9u + uint32_t(i - first)), sums,
                       stats);
        return sums;
    }

    // Shade, part 2: one hit's contribution to its texel's sums (secondary rays included).
    void addHit(TracedTile& t, size_t i, uint32_t seed, SampleSums& sums, BakeStats& stats) const {
        const BakeHit& hit = t.hits[i];
        const BakeOptions& o = mOptions;
        // The hit's triangle in the attributes' mesh (a group's scene holds a part).
        const uint32_t tri = o.highTriangles.empty() ? hit.triangle : o.highTriangles[hit.triangle];
        const glm::vec3& w = hit.barycentric;
        // The tangent-space solve is scale-invariant: only the object-space map needs the
        // unit normal.
        glm::vec3 normal = mHigh.interpolatedNormal(hit);
        if (mNeeds.object || !(glm::dot(normal, normal) > 0)) normal = mHigh.shadingNormal(hit);
        const glm::vec3 surfaceNormal = normal;
        if (mNeeds.texturedNormals) normal = mAttributes->texturedNormal(tri, w, normal);
        sums.object += normal;
        if (mNeeds.tangent && !mNeeds.packetTangents)
            sums.tangent +=
                objectToTangentFast(normal, mSurface.frame(t.samples[i], o.bitangent), o.bitangent);
        if (mNeeds.ao || mNeeds.bent) {
            Occlusion occlusion = castOcclusionRays(mHigh, hit, mOcclusionRays, seed, mNeeds.bent);
            sums.ao += occlusion.open;
            stats.aoRays += uint64_t(o.aoRays);
            // A normal texture turns the open direction as it turns the normal.
            if (mNeeds.bent && mNeeds.texturedNormals && normal != surfaceNormal)
                occlusion.bent = rotatedLike(occlusion.bent, glm::normalize(surfaceNormal), normal);
            if (mNeeds.bent)
                sums.bent += o.bentNormalObjectSpace
                                 ? occlusion.bent
                                 : glm::normalize(objectToTangentFast(
                                       occlusion.bent, mSurface.frame(t.samples[i], o.bitangent),
                                       o.bitangent));
        }
        if (mNeeds.thickness) {
            sums.thickness += castThicknessRays(mHigh, hit, mThicknessRays, seed ^ 0x5bd1e995u);
            stats.thicknessRays += uint64_t(o.aoRays);
        }
        if (!mNeeds.attributes) return;
        if (mNeeds.position)
            sums.position += (mHigh.hitPosition(hit) - mPositionBounds.min) * mPositionScale;
        // checkInputs: `attributes` is set for these maps.
        if (mNeeds.curvature) sums.curvature += mAttributes->curvatureAt(tri, w);
        if (mNeeds.vertexColor) sums.vertexColor += mAttributes->vertexColorAt(tri, w);
        if (mNeeds.materialChannels) {
            const MaterialSample m = mAttributes->materialAt(tri, w, mNeeds.materialChannels);
            sums.baseColor += m.baseColor;
            sums.emissive += m.emissive;
            sums.roughness += m.roughness, sums.metallic += m.metallic;
            sums.opacity += m.opacity, sums.occlusion += m.occlusion;
        }
        if (mNeeds.materialId) t.materialIds.push_back(mAttributes->materialColorOf(tri));
        if (mNeeds.partId) t.partIds.push_back(mAttributes->partColorOf(tri));
    }

    // Shade, part 3: a texel's values from its sums (the low surface's own where every sample
    // missed).
    TexelValues shade(const TracedTile& t, size_t first, const SampleSums& sums) const {
        const TexelSample& s0 = t.samples[first];
        const int hits = sums.hitCount;
        TexelValues v;
        // One sample's tangent normal is unit already.
        v.tangentNormal =
            mSamples == 1 && hits ? sums.tangent : safeNormalize(sums.tangent, glm::vec3(0, 0, 1));
        const glm::vec3 lowNormal =
            hits ? glm::vec3(0.0f)
                 : safeNormalize(mSurface.frame(s0, BitangentMode::kPerPixel).normal,
                                 glm::vec3(0, 0, 1));
        if (mNeeds.object)
            v.objectNormal = hits ? safeNormalize(sums.object, lowNormal) : lowNormal;
        if (mNeeds.bent)
            v.bentNormal =
                safeNormalize(sums.bent, !mOptions.bentNormalObjectSpace ? glm::vec3(0, 0, 1)
                                         : hits ? safeNormalize(sums.object, lowNormal)
                                                : lowNormal);
        const float hitWeight = float(std::max(1, hits));
        v.height = hits > 1 ? sums.height / float(hits) : sums.height;
        v.ao = hits > 1 ? sums.ao / float(hits) : (hits ? sums.ao : 1.0f);
        v.missShare = float(mSamples - hits) / float(mSamples);
        v.curvature = sums.curvature / hitWeight;
        v.thickness = sums.thickness / hitWeight;
        if (hits)
            v.position = sums.position / hitWeight;
        else {
            const LowTriangle& tri = mSurface.triangle(s0.triangle);
            v.position = (interpolateCorners(tri.position, s0.barycentric) - mPositionBounds.min) *
                         mPositionScale;
        }
        v.vertexColor = sums.vertexColor / hitWeight;
        v.baseColor = sums.baseColor / hitWeight;
        v.emissive = sums.emissive / hitWeight;
        v.roughness = sums.roughness / hitWeight, v.metallic = sums.metallic / hitWeight;
        v.opacity = sums.opacity / hitWeight, v.occlusion = sums.occlusion / hitWeight;
        v.materialColor = mostCommon(t.materialIds);
        v.partColor = mostCommon(t.partIds);
        return v;
    }

    // Encode: a covered texel's values into every map by its row's encoder (heights are
    // normalized afterwards, once the range is known) and into the height scratch.
    void encode(size_t texel, const TexelValues& v) {
        if (mNeeds.height) mHeights[texel] = v.height;
        for (const MapTarget& target : mTargets)
            bakeMapRow(target.kind)
                .encode(v, mScales, target.data + texel * size_t(target.channels));
    }

    // The misses and the stats, in tile order.
    void finish() {
        if (mTriangleMisses) {
            if (mOut.missesPerTriangle.empty())
                mOut.missesPerTriangle.assign(mLow.triangleCount(), 0);
            for (size_t t = 0; t < mLow.triangleCount(); ++t)
                mOut.missesPerTriangle[t] += mTriangleMisses[t].load(std::memory_order_relaxed);
            for (const auto& missed : mTileMisses)
                for (const TexelSample& m : missed)
                    mOut.missedSamples.push_back({m, mOptions.group});
        }
        for (const BakeStats& s : mTileStats) {
            mOut.stats.coveredTexels += s.coveredTexels;
            mOut.stats.rays += s.rays;
            mOut.stats.hits += s.hits;
            mOut.stats.misses += s.misses;
            mOut.stats.aoRays += s.aoRays;
            mOut.stats.thicknessRays += s.thicknessRays;
        }
    }

    const Mesh& mLow;
    const RayScene& mHigh;
    const BakeOptions& mOptions;
    BakeOutput& mOut;
    BakeHeights& mHeights;
    const MapNeeds mNeeds;
    const UvRasterizer mRaster;
    const int mSamples;
    const LowSurface mSurface;
    const RayDirections mDirections;
    const SecondaryRays mOcclusionRays, mThicknessRays;
    const TexelScales mScales;
    const HighAttributes* mAttributes;
    const Bounds mPositionBounds;
    glm::vec3 mPositionScale{0.0f};
    std::vector<MapTarget> mTargets;
    std::vector<BakeStats> mTileStats;
    std::unique_ptr<std::atomic<uint32_t>[]> mTriangleMisses;
    std::vector<std::vector<TexelSample>> mTileMisses;
    std::once_flag mMissesSeen;
};

} // namespace

void bakeMapsInto(const Mesh& low, const CageCorners& cage, const RayScene& high,
                  const BakeOptions& options, BakeOutput& out, BakeHeights& heights) {
    checkInputs(low, cage, options);
    TileBaker(low, cage, high, options, out, heights).bake();
}

RayDirections rayDirectionsOf(const Mesh& low, const CageCorners& cage,
                              const BakeOptions& options) {
    RayDirectionOptions rays;
    rays.mode = options.rays;
    rays.skewMask = options.skewMask;
    rays.uvSet = options.uvSet;
    rays.blendMeshUnits = options.rayBlendMeshUnits;
    if (!(rays.blendMeshUnits >= 0) && rays.mode == RayMode::kAuto && !rays.skewMask) {
        float cageReach = 0;
        if (options.maxFrontMeshUnits < 0 || options.maxBackMeshUnits < 0)
            for (size_t c = 0; c < low.indices.size(); ++c)
                cageReach = std::max(
                    cageReach, glm::length(cage.positions[c] - low.positions[low.indices[c]]));
        const float front = options.maxFrontMeshUnits >= 0 ? options.maxFrontMeshUnits : cageReach;
        const float back = options.maxBackMeshUnits >= 0 ? options.maxBackMeshUnits : cageReach;
        rays.blendMeshUnits = 2 * std::max(front, back);
    }
    return RayDirections(low, rays);
}

std::vector<BakeRay> bakeRays(const Mesh& low, const CageCorners& cage,
                              const BakeOptions& options) {
    checkInputs(low, cage, options);
    const std::vector<glm::vec2> uvs =
        bakeCornerUvs(low, options.uvSet, options.udimTile, options.lowTriangles);
    const UvRasterizer raster(uvs, options.width, options.height, options.samplesPerTexel);
    const LowSurface surface(low, cage);
    const RayDirections directions = rayDirectionsOf(low, cage, options);
    std::vector<std::vector<BakeRay>> perTile(raster.tileCount());
    parallelFor(raster.tileCount(), 1, [&](size_t begin, size_t end) {
        std::vector<TexelSample> tileSamples;
        for (size_t tile = begin; tile < end; ++tile) {
            raster.sampleTile(tile, tileSamples);
            perTile[tile].reserve(tileSamples.size());
            for (const TexelSample& s : tileSamples) {
                float front, cosine;
                const float straightness = directions.straightness(
                    s, interpolateCorners(surface.triangle(s.triangle).position, s.barycentric));
                perTile[tile].push_back(directedSampleRay(surface, s, straightness,
                                                          options.maxFrontMeshUnits,
                                                          options.maxBackMeshUnits, front, cosine));
            }
        }
    });
    std::vector<BakeRay> rays;
    for (const auto& tileRays : perTile) rays.insert(rays.end(), tileRays.begin(), tileRays.end());
    return rays;
}

} // namespace meso
