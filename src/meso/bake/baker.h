// The baker: maps of a fine ("high") mesh in the UV atlas of a coarse ("low") one. Every texel
// of the low mesh's atlas (or every stratified sub-texel sample, texel_sampler.h) becomes a ray
// from the cage (cage.h) through the low surface; the nearest hit on the high mesh within the
// accepted interval gives its normal, distance and occlusion.
//
// Ray of a sample (ray_directions.h): from outside the low surface through it, along the
// averaged normal (from the cage point), the low's own shading normal (straight), or a blend of
// the two that is averaged at hard edges and straight away from them (auto, the default). It
// accepts hits from maxFront outside to maxBack inside the low surface, both depths along the
// low's normal (a leaning ray is longer by 1 / cos θ); without them, the cage point's depth.
// The first hit from the start wins. Its signed height is its depth along the normal (mesh
// units, positive outside the low surface).
#pragma once

#include <meso/bake/bake_maps.h>
#include <meso/bake/cage.h>
#include <meso/bake/high_attributes.h>
#include <meso/bake/ray_directions.h>
#include <meso/bake/ray_scene.h>
#include <meso/bake/udim_tiles.h>
#include <meso/core/huge_pages.h>
#include <meso/core/image.h>
#include <meso/core/result.h>
#include <meso/mesh/mesh.h>
#include <meso/tangent/frame.h>

#include <string>
#include <vector>

namespace meso {

struct BakeOptions {
    int width = 1024, height = 1024;
    int samplesPerTexel = 1; // a perfect square
    std::vector<BakeMap> maps{BakeMap::kNormal};
    float maxFrontMeshUnits = -1; // depth along the normal; < 0: the cage point's, per sample
    float maxBackMeshUnits = -1;  // depth along the normal; < 0: the cage point's, per sample
    RayMode rays = RayMode::kAuto;
    // auto: the distance from a hard edge where rays become straight; < 0: twice the larger of
    // the two reaches (the cage's largest distance where they are the cage's).
    float rayBlendMeshUnits = -1;
    // A skew mask in the low's UVs (0 averaged, 1 straight) that sets the blend instead of
    // `rays`; not owned, may be null.
    const Image* skewMask = nullptr;
    BitangentMode bitangent = BitangentMode::kPerPixel;
    int aoRays = 16;
    float aoDistanceMeshUnits = 1; // occluders farther than this do not count
    // Curvature maps: H·scale of ±1 reaches white / black (a sphere of radius `scale` is 1).
    float curvatureScaleMeshUnits = 0.01f;
    float thicknessDistanceMeshUnits = 1; // thickness maps: this depth is white (1)
    bool bentNormalObjectSpace = false;   // bent normals in object space instead of tangent
    // The high mesh's attributes (high_attributes.h): needed by the maps that read them
    // (bake_maps.h), and by unit-vector maps where they hold the high's normal textures.
    // `highTriangles` maps the scene's triangles to the attributes' mesh (a bake group's scene
    // holds a subset); empty: the same triangles.
    const HighAttributes* attributes = nullptr;
    std::vector<uint32_t> highTriangles;
    int uvSet = 0;
    // UDIM tile to bake, or -1 for the whole [0, 1]² atlas. Tile 1001 + u + 10·v covers UVs
    // [u, u + 1) × [v, v + 1) (u in 0..9): only the triangles whose UV centroid lies in it are
    // baked, shifted into [0, 1]².
    int udimTile = -1;
    // Empty, or one flag per low triangle: only the triangles flagged 1 are baked (a bake
    // group's low parts, bake_groups.h); the others collapse as other tiles' triangles do.
    std::vector<uint8_t> lowTriangles;
    uint32_t group = 0; // recorded with missed samples (bake groups: the group's index)
};

struct MissedSample {
    TexelSample sample;
    uint32_t group = 0; // BakeOptions::group of the bake that missed
};

struct BakeStats {
    uint64_t coveredTexels = 0;
    uint64_t rays = 0; // primary rays, one per sample
    uint64_t hits = 0;
    uint64_t misses = 0;
    uint64_t aoRays = 0; // occlusion rays (ao and bent normals share them)
    uint64_t thicknessRays = 0;
};

struct BakeOutput {
    std::vector<Image> maps; // in the order of BakeOptions::maps, width × height each
    // 0 empty, 1 island texel, 2 island texel with a hit; row-major. Zero from the kernel, so
    // that the ray stage's threads touch its pages first (core/huge_pages.h).
    std::vector<uint8_t, ZeroedPageAllocator<uint8_t>> coverage;
    // The misses, for the miss report (miss_report.h): per low triangle (empty without any),
    // and some of the missed samples (each tile's first 32, then every 16th, in tile order)
    // with the index of the bake group whose scene they missed.
    std::vector<uint32_t> missesPerTriangle;
    std::vector<MissedSample> missedSamples;
    float heightMinMeshUnits = 0; // the range the height map was normalized with (computed only
    float heightMaxMeshUnits = 0; // with a height or displacement map; 0 .. 0 otherwise)
    BakeStats stats;
};

// Bakes every requested map in one pass. `low` must have normals, tangents (MikkTSpace, as
// withTangents makes them) and UV set options.uvSet; `cage` has one entry per corner of `low`.
// Texels outside every island stay 0 (padding.h fills them); covered texels whose rays all miss
// get the low surface's own values (flat normal, height 0, AO 1). Same bytes at any thread
// count. Progress is shown on stderr when enabled.
BakeOutput bakeMaps(const Mesh& low, const CageCorners& cage, const RayScene& high,
                    const BakeOptions& options);

// bakeMaps in steps, for several scenes into one set of maps (bake groups, bake_groups.h):
// emptyBakeOutput and emptyBakeHeights size the arrays; each bakeMapsInto writes the texels of
// its low triangles that no earlier call covered (heights in mesh units) and adds its stats;
// normalizeBakedHeights then sets the height range over every hit and normalizes the height
// map with it. bakeMaps is exactly these with one scene.
using BakeHeights = std::vector<float, ZeroedPageAllocator<float>>;
BakeOutput emptyBakeOutput(const BakeOptions& options);
BakeHeights emptyBakeHeights(const BakeOptions& options);
void bakeMapsInto(const Mesh& low, const CageCorners& cage, const RayScene& high,
                  const BakeOptions& options, BakeOutput& out, BakeHeights& heights);
void normalizeBakedHeights(BakeOutput& out, const BakeHeights& heights, const BakeOptions& options);

// The ray directions bakeMaps uses for `low` with `options` (ray_directions.h): auto blends
// over rayBlendMeshUnits, else twice the larger reach.
RayDirections rayDirectionsOf(const Mesh& low, const CageCorners& cage, const BakeOptions& options);

// The primary rays the baker casts, in its order (for the benchmark's bare Embree loop).
std::vector<BakeRay> bakeRays(const Mesh& low, const CageCorners& cage, const BakeOptions& options);

} // namespace meso
