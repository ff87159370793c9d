// The baker's ray stage. Method: the lecture's "Normal Maps Erzeugen" (per texel: the low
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
#include <meso/bake/texel_sampler.h>
#include <meso/core/check.h>
#include <meso/core/parallel.h>
#include <meso/core/progress.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace meso {

const char* toString(BakeMap map) {
    switch (map) {
    case BakeMap::kNormal: return "normal";
    case BakeMap::kObjectNormal: return "object-normal";
    case BakeMap::kHeight: return "height";
    case BakeMap::kDisplacement: return "displacement";
    case BakeMap::kAmbientOcclusion: return "ao";
    case BakeMap::kMissMask: return "misses";
    }
    return "?";
}

int channelCount(BakeMap map) {
    return map == BakeMap::kNormal || map == BakeMap::kObjectNormal ? 3 : 1;
}

namespace {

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
void castPacket(const LowSurface& surface, const RayScene& high, const BakeOptions& options,
                const TexelSample* samples, int count, uint8_t* hit, float* height, BakeHit* hits,
                TangentLanes* tangents) {
    alignas(64) RayPacket16 packet;
    alignas(64) int32_t valid[16];
    alignas(64) float fronts[16];
    setupPacketRays(surface, samples, count, options.maxFrontMeshUnits, options.maxBackMeshUnits,
                    packet, fronts, valid);
    high.intersect16(packet, valid);
    for (int i = 0; i < count; ++i) {
        const bool h = packet.hit(i);
        hit[i] = uint8_t(h);
        height[i] = h ? fronts[i] - packet.tFar[i] : 0.0f;
    }
    if (hits)
        for (int i = 0; i < count; ++i) hits[i] = packet.hitOf(i);
    if (tangents)
        shadeTangentNormals(surface, high, packet, samples, count, options.bitangent, tangents->x,
                            tangents->y, tangents->z);
}

uint32_t hash32(uint32_t x) {
    x ^= x >> 16, x *= 0x7feb352du;
    x ^= x >> 15, x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

float unitFloat(uint32_t bits) { return float(bits >> 8) * (1.0f / 16777216.0f); }

// Share of cosine-weighted rays from the hit that escape within aoDistance.
float ambientOcclusion(const RayScene& high, const BakeHit& hit, const BakeOptions& options,
                       float offset, uint32_t seed) {
    const glm::vec3 n = high.shadingNormal(hit);
    glm::vec3 g = high.faceNormal(hit.triangle);
    if (glm::dot(g, n) < 0) g = -g;
    const glm::vec3 origin = high.hitPosition(hit) + offset * g;
    // Orthonormal basis around n (Duff et al., "Building an Orthonormal Basis, Revisited", 2017).
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z), b = n.x * n.y * a;
    const glm::vec3 t1(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
    const glm::vec3 t2(b, sign + n.y * n.y * a, -n.y);
    const int strata = std::max(1, int(std::sqrt(double(options.aoRays))));
    int open = 0;
    for (int k = 0; k < options.aoRays; ++k) {
        const uint32_t h = hash32(seed ^ hash32(uint32_t(k) * 0x9e3779b9u));
        // Stratified over a strata × strata grid where k falls in it, jittered by the hash.
        const int cell = k % (strata * strata);
        const float u1 = (float(cell % strata) + unitFloat(h)) / float(strata);
        const float u2 = (float(cell / strata) + unitFloat(hash32(h))) / float(strata);
        const float r = std::sqrt(u1), phi = 2.0f * std::numbers::pi_v<float> * u2;
        const float x = r * std::cos(phi), y = r * std::sin(phi);
        const float z = std::sqrt(std::max(0.0f, 1.0f - u1));
        glm::vec3 d = x * t1 + y * t2 + z * n;
        if (glm::dot(d, g) <= 0) d -= 2.0f * glm::dot(d, g) * g; // keep above the triangle
        BakeRay ray{origin, glm::normalize(d), 0.0f, options.aoDistanceMeshUnits};
        open += !high.occluded(ray);
    }
    return options.aoRays > 0 ? float(open) / float(options.aoRays) : 1.0f;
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
    const Bounds bounds = computeBounds(high.mesh());
    // AO rays leave the hit this far along its face normal, past rounding of the hit point.
    const float aoOffset = 1e-5f * glm::length(bounds.extent());

    // Per-texel heights only where a height map needs its range; coverage 2 marks a hit.
    auto wants = [&](BakeMap m) {
        return std::find(options.maps.begin(), options.maps.end(), m) != options.maps.end();
    };
    const bool wantHeight = wants(BakeMap::kHeight) || wants(BakeMap::kDisplacement);
    const bool wantAo = wants(BakeMap::kAmbientOcclusion);
    const bool wantTangent = wants(BakeMap::kNormal);
    const bool wantObject = wants(BakeMap::kObjectNormal);
    // The object-space map needs each hit's unit normal: that path shades sample by sample.
    const bool packetTangents = wantTangent && !wantObject;
    MESO_CHECK(out.maps.size() == options.maps.size() &&
                   out.coverage.size() == size_t(options.width) * size_t(options.height) &&
                   heights.size() == (wantHeight ? out.coverage.size() : 0),
               "bakeMapsInto takes emptyBakeOutput's and emptyBakeHeights' arrays");

    const LowSurface surface(low, cage);
    // What a texel's samples need beyond hit and height: BakeHit records for the maps shaded
    // sample by sample (object normals, AO, and tangent normals where packets do not shade them).
    const bool needHits = wantObject || wantAo || (wantTangent && !packetTangents);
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
    auto writeTexel = [&](size_t texel, glm::vec3 tangentNormal, glm::vec3 objectNormal,
                          float height, float ao, float missShare) {
        if (wantHeight) heights[texel] = height;
        for (const MapTarget& target : targets) {
            float* px = target.data + texel * size_t(target.channels);
            switch (target.kind) {
            case BakeMap::kNormal:
                for (int c = 0; c < 3; ++c) px[c] = 0.5f * tangentNormal[c] + 0.5f;
                break;
            case BakeMap::kObjectNormal:
                for (int c = 0; c < 3; ++c) px[c] = 0.5f * objectNormal[c] + 0.5f;
                break;
            case BakeMap::kHeight:
            case BakeMap::kDisplacement: px[0] = height; break;
            case BakeMap::kAmbientOcclusion: px[0] = ao; break;
            case BakeMap::kMissMask: px[0] = missShare; break;
            }
        }
    };
    std::vector<BakeStats> tileStats(raster.tileCount());
    Progress progress("baking", raster.tileCount(), "tiles");
    parallelFor(raster.tileCount(), 1, [&](size_t begin, size_t end) {
        // Scratch reused across the tiles a thread runs (contents never carry over).
        thread_local std::vector<TexelSample> tileSamples;
        thread_local std::vector<uint8_t> hitFlags;
        thread_local std::vector<float> sampleHeights;
        thread_local std::vector<BakeHit> hits;
        thread_local std::vector<float> tangentX, tangentY, tangentZ;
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
                castPacket(surface, high, options, &tileSamples[i],
                           int(std::min<size_t>(16, n - i)), &hitFlags[i], &sampleHeights[i],
                           needHits ? &hits[i] : nullptr, packetTangents ? &lanes : nullptr);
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
                    const glm::vec3 tangentNormal =
                        hit && packetTangents ? glm::vec3(tangentX[i], tangentY[i], tangentZ[i])
                                              : glm::vec3(0, 0, 1);
                    // No object-normal or AO map takes this path.
                    writeTexel(texel, tangentNormal, glm::vec3(0.0f), sampleHeights[i], 1.0f,
                               hit ? 0.0f : 1.0f);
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
                glm::vec3 tangentSum(0.0f), objectSum(0.0f);
                float heightSum = 0, aoSum = 0;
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
                    // The tangent-space solve is scale-invariant: only the object-space map
                    // needs the unit normal.
                    glm::vec3 normal = high.interpolatedNormal(hit);
                    if (wantObject || !(glm::dot(normal, normal) > 0))
                        normal = high.shadingNormal(hit);
                    objectSum += normal;
                    if (wantTangent && !packetTangents)
                        tangentSum += objectToTangentFast(
                            normal, surface.frame(tileSamples[i], options.bitangent),
                            options.bitangent);
                    if (wantAo) {
                        const uint32_t seed =
                            hash32(uint32_t(texel) * 0x9e3779b9u + uint32_t(i - first));
                        aoSum += ambientOcclusion(high, hit, options, aoOffset, seed);
                        stats.aoRays += uint64_t(options.aoRays);
                    }
                }
                stats.rays += uint64_t(samples);
                stats.hits += uint64_t(hitCount);
                stats.misses += uint64_t(samples - hitCount);
                ++stats.coveredTexels;
                if (out.coverage[texel]) continue; // an earlier scene's (bake groups)
                out.coverage[texel] = hitCount > 0 ? 2 : 1;
                // One sample's tangent normal is unit already.
                const glm::vec3 tangentNormal = samples == 1 && hitCount
                                                    ? tangentSum
                                                    : safeNormalize(tangentSum, glm::vec3(0, 0, 1));
                glm::vec3 objectNormal(0.0f);
                if (wantObject) {
                    objectNormal = safeNormalize(objectSum, glm::vec3(0.0f));
                    if (objectNormal == glm::vec3(0.0f)) // no hit: the low surface's own normal
                        objectNormal = safeNormalize(
                            surface.frame(s0, BitangentMode::kPerPixel).normal, glm::vec3(0, 0, 1));
                }
                const float height = hitCount > 1 ? heightSum / float(hitCount) : heightSum;
                const float ao = hitCount > 1 ? aoSum / float(hitCount) : (hitCount ? aoSum : 1.0f);
                writeTexel(texel, tangentNormal, objectNormal, height, ao,
                           float(samples - hitCount) / float(samples));
            }
            tileStats[tile] = stats;
            progress.advance(1);
        }
    });
    progress.finish();
    for (const BakeStats& s : tileStats) {
        out.stats.coveredTexels += s.coveredTexels;
        out.stats.rays += s.rays;
        out.stats.hits += s.hits;
        out.stats.misses += s.misses;
        out.stats.aoRays += s.aoRays;
    }
}

std::vector<BakeRay> bakeRays(const Mesh& low, const CageCorners& cage,
                              const BakeOptions& options) {
    checkInputs(low, cage, options);
    const std::vector<glm::vec2> uvs =
        cornerUvs(low, options.uvSet, options.udimTile, options.lowTriangles);
    const UvRasterizer raster(uvs, options.width, options.height, options.samplesPerTexel);
    const LowSurface surface(low, cage);
    std::vector<std::vector<BakeRay>> perTile(raster.tileCount());
    parallelFor(raster.tileCount(), 1, [&](size_t begin, size_t end) {
        std::vector<TexelSample> tileSamples;
        for (size_t tile = begin; tile < end; ++tile) {
            raster.sampleTile(tile, tileSamples);
            perTile[tile].reserve(tileSamples.size());
            for (const TexelSample& s : tileSamples) {
                float front;
                perTile[tile].push_back(sampleRay(surface, s, options.maxFrontMeshUnits,
                                                  options.maxBackMeshUnits, front));
            }
        }
    });
    std::vector<BakeRay> rays;
    for (const auto& tileRays : perTile) rays.insert(rays.end(), tileRays.begin(), tileRays.end());
    return rays;
}

} // namespace meso
