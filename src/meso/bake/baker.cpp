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

// One UV per corner. With a UDIM tile, the tile's triangles are shifted into [0, 1]² and every
// other triangle collapses to a point outside it, which the rasterizer skips (zero area): a
// triangle that reaches over a tile border is baked into its centroid's tile only.
std::vector<glm::vec2> cornerUvs(const Mesh& low, int uvSet, int udimTile,
                                 const std::vector<uint8_t>& lowTriangles) {
    std::vector<glm::vec2> uvs(low.indices.size());
    for (size_t c = 0; c < uvs.size(); ++c) uvs[c] = low.uvSets[size_t(uvSet)][low.indices[c]];
    if (!lowTriangles.empty())
        for (size_t c = 0; c < uvs.size(); c += 3)
            if (!lowTriangles[c / 3]) uvs[c] = uvs[c + 1] = uvs[c + 2] = glm::vec2(-1.0f);
    if (udimTile < 0) return uvs;
    const glm::vec2 origin = udimTileOrigin(udimTile);
    for (size_t c = 0; c < uvs.size(); c += 3) {
        const bool inside = udimTileOf(uvs[c], uvs[c + 1], uvs[c + 2]) == udimTile;
        for (size_t k = c; k < c + 3; ++k) uvs[k] = inside ? uvs[k] - origin : glm::vec2(-1.0f);
    }
    return uvs;
}

} // namespace

int udimTileOf(glm::vec2 a, glm::vec2 b, glm::vec2 c) {
    const glm::vec2 centroid = (a + b + c) / 3.0f;
    if (!(centroid.x >= 0 && centroid.x < 10 && centroid.y >= 0 && centroid.y < 100)) return -1;
    return 1001 + int(std::floor(centroid.x)) + 10 * int(std::floor(centroid.y));
}

UdimTiles findUdimTiles(const Mesh& low, int uvSet) {
    UdimTiles found;
    std::vector<bool> used(1000, false);
    const std::vector<glm::vec2>& uv = low.uvSets[size_t(uvSet)];
    for (size_t c = 0; c + 2 < low.indices.size(); c += 3) {
        const int tile =
            udimTileOf(uv[low.indices[c]], uv[low.indices[c + 1]], uv[low.indices[c + 2]]);
        if (tile < 0)
            ++found.outsideTriangles;
        else
            used[size_t(tile - 1001)] = true;
    }
    for (int t = 0; t < 1000; ++t)
        if (used[size_t(t)]) found.tiles.push_back(1001 + t);
    return found;
}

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

void bakeMapsInto(const Mesh& low, const CageCorners& cage, const RayScene& high,
                  const BakeOptions& options, BakeOutput& out, BakeHeights& heights) {
    checkInputs(low, cage, options);
    const std::vector<glm::vec2> uvs =
        cornerUvs(low, options.uvSet, options.udimTile, options.lowTriangles);
    const UvRasterizer raster(uvs, options.width, options.height, options.samplesPerTexel);
    const int samples = raster.samplesPerTexel();
    const Bounds& bounds = high.bounds();
    // AO rays leave the hit this far along its face normal, past rounding of the hit point.
    const float aoOffset = 1e-5f * glm::length(bounds.extent());

    // Per-texel heights only where a height map needs its range; coverage 2 marks a hit.
    auto wants = [&](BakeMap m) {
        return std::find(options.maps.begin(), options.maps.end(), m) != options.maps.end();
    };
    const bool wantHeight = wants(BakeMap::kHeight) || wants(BakeMap::kDisplacement);
    const bool wantAo = wants(BakeMap::kAmbientOcclusion);
    const bool wantBent = wants(BakeMap::kBentNormal);
    const bool wantThickness = wants(BakeMap::kThickness);
    const bool wantTangent = wants(BakeMap::kNormal);
    const bool wantObject = wants(BakeMap::kObjectNormal);
    // Maps read from the hit's surface beyond its normal (high_attributes.h, the position).
    const bool wantCurvature = wants(BakeMap::kCurvature);
    const bool wantPosition = wants(BakeMap::kPosition);
    const bool wantVertexColor = wants(BakeMap::kVertexColor);
    const bool wantBaseColor = wants(BakeMap::kBaseColor);
    const bool wantMaterialId = wants(BakeMap::kMaterialId);
    const bool wantPartId = wants(BakeMap::kPartId);
    // The material channels the maps read (high_attributes.h).
    const unsigned materialChannels = (wantBaseColor ? kChannelBaseColor : 0u) |
                                      (wants(BakeMap::kOpacity) ? kChannelOpacity : 0u) |
                                      (wants(BakeMap::kRoughness) ? kChannelRoughness : 0u) |
                                      (wants(BakeMap::kMetallic) ? kChannelMetallic : 0u) |
                                      (wants(BakeMap::kEmissive) ? kChannelEmissive : 0u) |
                                      (wants(BakeMap::kOcclusion) ? kChannelOcclusion : 0u);
    const HighAttributes* attributes = options.attributes;
    // The high's normal textures turn the hit's normal for every map made of normals.
    const bool texturedNormals =
        attributes && attributes->hasNormalTextures() && (wantTangent || wantObject || wantBent);
    const bool wantAttributes =
        wantPosition || texturedNormals ||
        std::any_of(options.maps.begin(), options.maps.end(), readsHighAttributes);
    // The object-space map needs each hit's unit normal, a textured normal the hit's material:
    // those paths shade sample by sample.
    const bool packetTangents = wantTangent && !wantObject && !texturedNormals;
    MESO_CHECK(out.maps.size() == options.maps.size() &&
                   out.coverage.size() == size_t(options.width) * size_t(options.height) &&
                   heights.size() == (wantHeight ? out.coverage.size() : 0),
               "bakeMapsInto takes emptyBakeOutput's and emptyBakeHeights' arrays");
    const SecondaryRays occlusionRays{options.aoRays, options.aoDistanceMeshUnits, aoOffset};
    const SecondaryRays thicknessRays{options.aoRays, options.thicknessDistanceMeshUnits, aoOffset};
    const TexelScales scales{options.curvatureScaleMeshUnits, options.thicknessDistanceMeshUnits};
    const Bounds positionBounds = attributes ? attributes->bounds : bounds;
    // A flat side of the bounds maps to 0.
    glm::vec3 positionScale(0.0f);
    for (int c = 0; c < 3; ++c)
        if (positionBounds.extent()[c] > 0) positionScale[c] = 1.0f / positionBounds.extent()[c];

    const LowSurface surface(low, cage);
    const RayDirections directions = rayDirectionsOf(low, cage, options);
    // What a texel's samples need beyond hit and height: BakeHit records for the maps shaded
    // sample by sample (object normals, secondary rays, attributes, and tangent normals where
    // packets do not shade them).
    const bool needHits = wantObject || wantAo || wantBent || wantThickness || wantAttributes ||
                          (wantTangent && !packetTangents);
    // One sample per texel and only per-packet results: texels are written straight from them.
    const bool singleSampleTexels = samples == 1 && !needHits;
    struct MapTarget {
        BakeMap kind;
        float* data;
        int channels;
    };
    std::vector<MapTarget> targets;
    for (size_t m = 0; m < options.maps.size(); ++m)
        targets.push_back({options.maps[m], out.maps[m].data(), out.maps[m].channels()});
    // A covered texel's values into every map (heights are normalized below, once the range
    // is known) and into the height scratch.
    auto writeTexel = [&](size_t texel, const TexelValues& v) {
        if (wantHeight) heights[texel] = v.height;
        for (const MapTarget& target : targets)
            bakeMapRow(target.kind)
                .encode(v, scales, target.data + texel * size_t(target.channels));
    };
    // writeTexel for the maps of the one-sample path, without the full set of values.
    auto writeFastTexel = [&](size_t texel, glm::vec3 tangentNormal, float height,
                              float missShare) {
        if (wantHeight) heights[texel] = height;
        for (const MapTarget& target : targets) {
            float* px = target.data + texel * size_t(target.channels);
            if (target.kind == BakeMap::kNormal)
                for (int c = 0; c < 3; ++c) px[c] = 0.5f * tangentNormal[c] + 0.5f;
            else if (target.kind == BakeMap::kMissMask)
                px[0] = missShare;
            else // height, displacement
                px[0] = height;
        }
    };
    // The id of a texel whose samples disagree: the most common one, the first seen on ties.
    auto mostCommon = [](const glm::vec3* colors, int count) {
        int best = 0, bestVotes = 0;
        for (int i = 0; i < count; ++i) {
            int votes = 0;
            for (int j = 0; j < count; ++j) votes += colors[j] == colors[i];
            if (votes > bestVotes) best = i, bestVotes = votes;
        }
        return count > 0 ? colors[best] : glm::vec3(0.0f);
    };
    std::vector<BakeStats> tileStats(raster.tileCount());
    // Misses for the miss report: counts per low triangle (atomic: sums do not depend on the
    // order) and, per tile, a subset of the missed samples fixed by their place in the tile.
    std::unique_ptr<std::atomic<uint32_t>[]> triangleMisses;
    std::vector<std::vector<TexelSample>> tileMisses(raster.tileCount());
    std::once_flag missesSeen;
    Progress progress("baking", raster.tileCount(), "tiles");
    parallelFor(raster.tileCount(), 1, [&](size_t begin, size_t end) {
        // Scratch reused across the tiles a thread runs (contents never carry over).
        thread_local std::vector<TexelSample> tileSamples;
        thread_local std::vector<uint8_t> hitFlags;
        thread_local std::vector<float> sampleHeights;
        thread_local std::vector<BakeHit> hits;
        thread_local std::vector<float> tangentX, tangentY, tangentZ;
        thread_local std::vector<glm::vec3> materialIds, partIds;
        for (size_t tile = begin; tile < end; ++tile) {
            raster.sampleTile(tile, tileSamples);
            const size_t n = tileSamples.size();
            hitFlags.resize(n), sampleHeights.resize(n);
            hits.resize(needHits ? n : 0);
            for (auto* lanes : {&tangentX, &tangentY, &tangentZ})
                lanes->resize(packetTangents ? n : 0);
            for (size_t i = 0; i < n; i += 16) {
                TangentLanes lanes{packetTangents ? &tangentX[i] : nullptr,
                                   packetTangents ? &tangentY[i] : nullptr,
                                   packetTangents ? &tangentZ[i] : nullptr};
                castPacket(surface, directions, high, options, &tileSamples[i],
                           int(std::min<size_t>(16, n - i)), &hitFlags[i], &sampleHeights[i],
                           needHits ? &hits[i] : nullptr, packetTangents ? &lanes : nullptr);
            }
            for (size_t i = 0, missed = 0; i < n; ++i) {
                if (hitFlags[i]) continue;
                std::call_once(missesSeen, [&] {
                    triangleMisses.reset(new std::atomic<uint32_t>[low.triangleCount()]());
                });
                triangleMisses[tileSamples[i].triangle].fetch_add(1, std::memory_order_relaxed);
                if (missed < kKeptMissesPerTile || missed % kMissStride == 0)
                    tileMisses[tile].push_back(tileSamples[i]);
                ++missed;
            }

            // Counted locally: neighbouring tiles' records share cache lines across threads.
            BakeStats stats;
            if (singleSampleTexels) {
                uint64_t hitCount = 0;
                for (size_t i = 0; i < n; ++i) {
                    const TexelSample& s = tileSamples[i];
                    const size_t texel = size_t(s.y) * size_t(options.width) + size_t(s.x);
                    const bool hit = hitFlags[i] != 0;
                    hitCount += hit;
                    if (out.coverage[texel]) continue; // an earlier scene's (bake groups)
                    out.coverage[texel] = uint8_t(1 + hit);
                    // Only normal, height, displacement and miss maps take this path.
                    const glm::vec3 tangentNormal =
                        hit && packetTangents ? glm::vec3(tangentX[i], tangentY[i], tangentZ[i])
                                              : glm::vec3(0, 0, 1);
                    writeFastTexel(texel, tangentNormal, sampleHeights[i], hit ? 0.0f : 1.0f);
                }
                stats.rays = stats.coveredTexels = n;
                stats.hits = hitCount;
                stats.misses = n - hitCount;
                tileStats[tile] = stats;
                progress.advance(1);
                continue;
            }
            for (size_t first = 0; first < n; first += size_t(samples)) {
                const TexelSample& s0 = tileSamples[first];
                const size_t texel = size_t(s0.y) * size_t(options.width) + size_t(s0.x);
                glm::vec3 tangentSum(0.0f), objectSum(0.0f), bentSum(0.0f);
                glm::vec3 positionSum(0.0f), vertexColorSum(0.0f), baseColorSum(0.0f);
                glm::vec3 emissiveSum(0.0f);
                float heightSum = 0, aoSum = 0, curvatureSum = 0, thicknessSum = 0;
                float roughnessSum = 0, metallicSum = 0, opacitySum = 0, occlusionSum = 0;
                materialIds.clear(), partIds.clear();
                int hitCount = 0;
                const size_t last = first + size_t(samples);
                // Misses add zeros (height and tangent), which changes no sum.
                for (size_t i = first; i < last; ++i) hitCount += hitFlags[i];
                for (size_t i = first; i < last; ++i) heightSum += sampleHeights[i];
                if (packetTangents)
                    for (size_t i = first; i < last; ++i)
                        tangentSum += glm::vec3(tangentX[i], tangentY[i], tangentZ[i]);
                for (size_t i = first; i < last && needHits; ++i) {
                    if (!hitFlags[i]) continue;
                    const BakeHit& hit = hits[i];
                    // The hit's triangle in the attributes' mesh (a group's scene holds a part).
                    const uint32_t t = options.highTriangles.empty()
                                           ? hit.triangle
                                           : options.highTriangles[hit.triangle];
                    const glm::vec3& w = hit.barycentric;
                    // The tangent-space solve is scale-invariant: only the object-space map
                    // needs the unit normal.
                    glm::vec3 normal = high.interpolatedNormal(hit);
                    if (wantObject || !(glm::dot(normal, normal) > 0))
                        normal = high.shadingNormal(hit);
                    const glm::vec3 surfaceNormal = normal;
                    if (texturedNormals) normal = attributes->texturedNormal(t, w, normal);
                    objectSum += normal;
                    if (wantTangent && !packetTangents)
                        tangentSum += objectToTangentFast(
                            normal, surface.frame(tileSamples[i], options.bitangent),
                            options.bitangent);
                    const uint32_t seed =
                        hash32(uint32_t(texel) * 0x9e3779b9u + uint32_t(i - first));
                    if (wantAo || wantBent) {
                        Occlusion o = castOcclusionRays(high, hit, occlusionRays, seed, wantBent);
                        aoSum += o.open;
                        stats.aoRays += uint64_t(options.aoRays);
                        // A normal texture turns the open direction as it turns the normal.
                        if (wantBent && texturedNormals && normal != surfaceNormal)
                            o.bent = rotatedLike(o.bent, glm::normalize(surfaceNormal), normal);
                        if (wantBent)
                            bentSum +=
                                options.bentNormalObjectSpace
                                    ? o.bent
                                    : glm::normalize(objectToTangentFast(
                                          o.bent, surface.frame(tileSamples[i], options.bitangent),
                                          options.bitangent));
                    }
                    if (wantThickness) {
                        thicknessSum +=
                            castThicknessRays(high, hit, thicknessRays, seed ^ 0x5bd1e995u);
                        stats.thicknessRays += uint64_t(options.aoRays);
                    }
                    if (wantAttributes) {
                        if (wantPosition)
                            positionSum +=
                                (high.hitPosition(hit) - positionBounds.min) * positionScale;
                        // checkInputs: `attributes` is set for these maps.
                        if (wantCurvature) curvatureSum += attributes->curvatureAt(t, w);
                        if (wantVertexColor) vertexColorSum += attributes->vertexColorAt(t, w);
                        if (materialChannels) {
                            const MaterialSample m = attributes->materialAt(t, w, materialChannels);
                            baseColorSum += m.baseColor;
                            emissiveSum += m.emissive;
                            roughnessSum += m.roughness, metallicSum += m.metallic;
                            opacitySum += m.opacity, occlusionSum += m.occlusion;
                        }
                        if (wantMaterialId) materialIds.push_back(attributes->materialColorOf(t));
                        if (wantPartId) partIds.push_back(attributes->partColorOf(t));
                    }
                }
                stats.rays += uint64_t(samples);
                stats.hits += uint64_t(hitCount);
                stats.misses += uint64_t(samples - hitCount);
                ++stats.coveredTexels;
                if (out.coverage[texel]) continue; // an earlier scene's (bake groups)
                out.coverage[texel] = hitCount > 0 ? 2 : 1;
                TexelValues v;
                // One sample's tangent normal is unit already.
                v.tangentNormal = samples == 1 && hitCount
                                      ? tangentSum
                                      : safeNormalize(tangentSum, glm::vec3(0, 0, 1));
                // No hit: the low surface's own normal and position.
                const glm::vec3 lowNormal =
                    hitCount ? glm::vec3(0.0f)
                             : safeNormalize(surface.frame(s0, BitangentMode::kPerPixel).normal,
                                             glm::vec3(0, 0, 1));
                if (wantObject)
                    v.objectNormal = hitCount ? safeNormalize(objectSum, lowNormal) : lowNormal;
                if (wantBent)
                    v.bentNormal =
                        safeNormalize(bentSum, !options.bentNormalObjectSpace ? glm::vec3(0, 0, 1)
                                               : hitCount ? safeNormalize(objectSum, lowNormal)
                                                          : lowNormal);
                const float hitWeight = float(std::max(1, hitCount));
                v.height = hitCount > 1 ? heightSum / float(hitCount) : heightSum;
                v.ao = hitCount > 1 ? aoSum / float(hitCount) : (hitCount ? aoSum : 1.0f);
                v.missShare = float(samples - hitCount) / float(samples);
                v.curvature = curvatureSum / hitWeight;
                v.thickness = thicknessSum / hitWeight;
                if (hitCount)
                    v.position = positionSum / hitWeight;
                else {
                    const LowTriangle& t = surface.triangle(s0.triangle);
                    v.position =
                        (interpolateCorners(t.position, s0.barycentric) - positionBounds.min) *
                        positionScale;
                }
                v.vertexColor = vertexColorSum / hitWeight;
                v.baseColor = baseColorSum / hitWeight;
                v.emissive = emissiveSum / hitWeight;
                v.roughness = roughnessSum / hitWeight, v.metallic = metallicSum / hitWeight;
                v.opacity = opacitySum / hitWeight, v.occlusion = occlusionSum / hitWeight;
                v.materialColor = mostCommon(materialIds.data(), int(materialIds.size()));
                v.partColor = mostCommon(partIds.data(), int(partIds.size()));
                writeTexel(texel, v);
            }
            tileStats[tile] = stats;
            progress.advance(1);
        }
    });
    progress.finish();
    if (triangleMisses) {
        if (out.missesPerTriangle.empty()) out.missesPerTriangle.assign(low.triangleCount(), 0);
        for (size_t t = 0; t < low.triangleCount(); ++t)
            out.missesPerTriangle[t] += triangleMisses[t].load(std::memory_order_relaxed);
        for (const auto& missed : tileMisses)
            for (const TexelSample& m : missed) out.missedSamples.push_back({m, options.group});
    }
    for (const BakeStats& s : tileStats) {
        out.stats.coveredTexels += s.coveredTexels;
        out.stats.rays += s.rays;
        out.stats.hits += s.hits;
        out.stats.misses += s.misses;
        out.stats.aoRays += s.aoRays;
        out.stats.thicknessRays += s.thicknessRays;
    }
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
        cornerUvs(low, options.uvSet, options.udimTile, options.lowTriangles);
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
