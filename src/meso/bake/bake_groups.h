// Bake groups: which low triangles bake against which high triangles. A production asset holds
// many parts placed as in the final model; a group's rays hit only its own high parts, so one
// part never picks up another's detail (Substance's "match by mesh name", Marmoset's groups).
//
// Name rule (--match name): a part's base name is its name with one trailing "_low", "_high",
// "_lo" or "_hi" removed, compared case-insensitively ("Barrel_LOW" and "barrel_high" pair;
// "grip" pairs with "grip_high"). Low and high parts of one base name form one group.
#pragma once

#include <meso/bake/baker.h>
#include <meso/bake/ray_scene.h>
#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace meso {

// The name with one _low / _high / _lo / _hi suffix removed, lower-cased.
std::string partBaseName(std::string_view name);

struct BakeGroup {
    std::string name;                  // the base name
    std::vector<uint8_t> lowTriangles; // per low triangle: 1 when it belongs to the group
    // The group's high triangles, ascending (their ids in the whole high): its scene's
    // triangle t is the high's triangle highTriangles[t].
    std::vector<uint32_t> highTriangles;
    // The group's own cage distances (explicit groups); < 0: the bake's.
    float extrude = -1, maxFront = -1, maxBack = -1;
};

// A bake group as a job lists it: part names of the low and the high mesh, as the files name
// them, and optional cage distances.
struct BakeGroupSpec {
    std::string name;
    std::vector<std::string> lowParts, highParts;
    float extrude = -1, maxFront = -1, maxBack = -1;
};

// The groups `specs` names. Errors (input, naming the file): a part name the mesh does not
// have, a low part in two groups, a mesh without parts. Low parts in no group are named in one
// warning and stay unbaked.
Result<std::vector<BakeGroup>> explicitGroups(const Mesh& low, const Mesh& high,
                                              const std::vector<BakeGroupSpec>& specs,
                                              const std::string& lowPath,
                                              const std::string& highPath,
                                              const std::function<void(const std::string&)>& warn);

// Pairs the parts of `low` and `high` by base name. Errors (input, naming the file): a mesh
// without parts, or no pair at all. Low parts without a high partner are named in one warning
// and stay unbaked (their texels stay empty, as outside the islands).
Result<std::vector<BakeGroup>>
matchPartsByName(const Mesh& low, const Mesh& high, const std::string& lowPath,
                 const std::string& highPath, const std::function<void(const std::string&)>& warn);

// One ray scene per group, all reading one copy of the high: its positions and normals (the
// whole mesh's, computed where it has none, as an unmatched bake shades) and the groups' index
// rows one group after another; each group's scene is its range (RayScene::buildRanges). The
// high's arrays are moved in; pass a copy where the high is still needed. Errors: a group
// without high triangles, or what RayScene::build reports, naming `highPath`.
Result<std::vector<RayScene>> buildGroupScenes(Mesh&& high, const std::vector<BakeGroup>& groups,
                                               const std::string& highPath,
                                               const RaySceneOptions& options = {});

// Bakes each group's low triangles against its own scene and joins the maps: texel by texel
// the group that covers it (groups do not share low triangles). Height maps are brought to the
// range of all groups' hits together. `scenes[g]` is group g's (buildGroupScenes). A group with
// its own extrude gets a cage extruded from `low` by it; its max-front / max-back replace the
// options'.
BakeOutput bakeGroupedMaps(const Mesh& low, const CageCorners& cage,
                           const std::vector<BakeGroup>& groups,
                           const std::vector<RayScene>& scenes, const BakeOptions& options);

} // namespace meso
