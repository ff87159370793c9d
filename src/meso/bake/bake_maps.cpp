// The bake-map table (bake_maps.h), apart from the baker itself so that code that only reads
// bake jobs needs none of it.
#include <meso/bake/bake_maps.h>

#include <algorithm>

namespace meso {

namespace {

void put3(float* texel, glm::vec3 v) { texel[0] = v.x, texel[1] = v.y, texel[2] = v.z; }

using V = const TexelValues&;
using S = const TexelScales&;

constexpr BakeMapRow kTable[] = {
    {BakeMap::kNormal, "normal", 3, MapContent::kData, PadBlend::kUnitVectors, 8, kNeedsNothing,
     true, "tangent-space normal (MikkTSpace), +Y green unless --y dx",
     [](V v, S, float* t) { put3(t, 0.5f * v.tangentNormal + 0.5f); }},
    {BakeMap::kObjectNormal, "object-normal", 3, MapContent::kData, PadBlend::kUnitVectors, 8,
     kNeedsNothing, true, "object-space normal",
     [](V v, S, float* t) { put3(t, 0.5f * v.objectNormal + 0.5f); }},
    {BakeMap::kHeight, "height", 1, MapContent::kData, PadBlend::kMean, 8, kNeedsNothing, false,
     "signed height along the low's normal, normalized over the hits (range in the metadata)",
     [](V v, S, float* t) { t[0] = v.height; }},
    {BakeMap::kDisplacement, "displacement", 1, MapContent::kData, PadBlend::kMean, 32,
     kNeedsNothing, false, "signed height in mesh units (floats: .exr or .tif)",
     [](V v, S, float* t) { t[0] = v.height; }},
    {BakeMap::kAmbientOcclusion, "ao", 1, MapContent::kData, PadBlend::kMean, 8, kNeedsNothing,
     false, "ambient occlusion traced on the high mesh (1 open)",
     [](V v, S, float* t) { t[0] = v.ao; }},
    {BakeMap::kMissMask, "misses", 1, MapContent::kData, PadBlend::kMean, 8, kNeedsNothing, false,
     "share of a texel's samples whose ray missed the high mesh",
     [](V v, S, float* t) { t[0] = v.missShare; }},
    {BakeMap::kCurvature, "curvature", 1, MapContent::kData, PadBlend::kMean, 8, kNeedsCurvature,
     false, "mean curvature of the high surface, 0.5 flat (--curvature-scale)",
     [](V v, S s, float* t) { t[0] = 0.5f + 0.5f * v.curvature * s.curvatureMeshUnits; }},
    {BakeMap::kThickness, "thickness", 1, MapContent::kData, PadBlend::kMean, 8, kNeedsNothing,
     false, "mean inward depth of the high mesh (--thickness-distance is white)",
     [](V v, S s, float* t) { t[0] = v.thickness / s.thicknessMeshUnits; }},
    {BakeMap::kBentNormal, "bent-normal", 3, MapContent::kData, PadBlend::kUnitVectors, 8,
     kNeedsNothing, true, "mean open direction of the occlusion rays (--space)",
     [](V v, S, float* t) { put3(t, 0.5f * v.bentNormal + 0.5f); }},
    {BakeMap::kPosition, "position", 3, MapContent::kData, PadBlend::kMean, 16, kNeedsBounds, false,
     "object-space position over the high mesh's bounds (16 bits or more)",
     [](V v, S, float* t) { put3(t, v.position); }},
    {BakeMap::kMaterialId, "material-id", 3, MapContent::kId, PadBlend::kFirst, 8, kNeedsMaterials,
     false, "a palette colour per material of the high mesh",
     [](V v, S, float* t) { put3(t, v.materialColor); }},
    {BakeMap::kPartId, "part-id", 3, MapContent::kId, PadBlend::kFirst, 8, kNeedsParts, false,
     "a palette colour per part of the high mesh", [](V v, S, float* t) { put3(t, v.partColor); }},
    {BakeMap::kVertexColor, "vertex-color", 3, MapContent::kColor, PadBlend::kMean, 8,
     kNeedsVertexColors, false, "the high mesh's vertex colours (sRGB)",
     [](V v, S, float* t) { put3(t, v.vertexColor); }},
    {BakeMap::kBaseColor, "base-color", 3, MapContent::kColor, PadBlend::kMean, 8, kNeedsMaterials,
     false, "the high material's base colour, factor × texture (sRGB)",
     [](V v, S, float* t) { put3(t, v.baseColor); }},
    {BakeMap::kRoughness, "roughness", 1, MapContent::kData, PadBlend::kMean, 8, kNeedsMaterials,
     false, "the high material's roughness, factor × texture",
     [](V v, S, float* t) { t[0] = v.roughness; }},
    {BakeMap::kMetallic, "metallic", 1, MapContent::kData, PadBlend::kMean, 8, kNeedsMaterials,
     false, "the high material's metalness, factor × texture",
     [](V v, S, float* t) { t[0] = v.metallic; }},
    {BakeMap::kEmissive, "emissive", 3, MapContent::kColor, PadBlend::kMean, 8, kNeedsMaterials,
     false, "the high material's emission, factor × texture (sRGB)",
     [](V v, S, float* t) { put3(t, v.emissive); }},
    {BakeMap::kOpacity, "opacity", 1, MapContent::kData, PadBlend::kMean, 8, kNeedsMaterials, false,
     "the high material's opacity (alpha), factor × texture",
     [](V v, S, float* t) { t[0] = v.opacity; }},
    {BakeMap::kOcclusion, "occlusion", 1, MapContent::kData, PadBlend::kMean, 8, kNeedsMaterials,
     false, "the high material's own occlusion texture (1 without one; traced: ao)",
     [](V v, S, float* t) { t[0] = v.occlusion; }},
};

} // namespace

std::span<const BakeMapRow> bakeMapTable() { return kTable; }

const BakeMapRow& bakeMapRow(BakeMap map) { return kTable[size_t(map)]; }

std::optional<BakeMap> parseBakeMap(std::string_view name) {
    for (const BakeMapRow& row : kTable)
        if (name == row.name) return row.map;
    return std::nullopt;
}

std::string bakeMapsMarkdown() {
    std::string out = "| map | channels | content | file bits | reads of the high | holds |\n"
                      "|---|---|---|---|---|---|\n";
    for (const BakeMapRow& row : kTable) {
        const char* content = row.content == MapContent::kData    ? "data"
                              : row.content == MapContent::kColor ? "colour (sRGB)"
                                                                  : "ids (never blended)";
        const char* bits = row.minimumBits == 32   ? "32 (float)"
                           : row.minimumBits == 16 ? "16 or more"
                                                   : "8 or more";
        std::string reads;
        const std::pair<unsigned, const char*> needs[] = {{kNeedsCurvature, "curvature"},
                                                          {kNeedsVertexColors, "vertex colours"},
                                                          {kNeedsParts, "parts"},
                                                          {kNeedsMaterials, "materials"},
                                                          {kNeedsBounds, "bounds"}};
        for (const auto& [flag, what] : needs)
            if (row.highNeeds & flag) reads += std::string(reads.empty() ? "" : ", ") + what;
        if (row.unitVectors) reads = "normal textures";
        out += "| `" + std::string(row.name) + "` | " + std::to_string(row.channels) + " | " +
               content + " | " + bits + " | " + (reads.empty() ? "—" : reads) + " | " + row.help +
               " |\n";
    }
    return out;
}

const char* toString(BakeMap map) { return bakeMapRow(map).name; }
int channelCount(BakeMap map) { return bakeMapRow(map).channels; }
bool isColorMap(BakeMap map) { return bakeMapRow(map).content != MapContent::kData; }
bool isIdMap(BakeMap map) { return bakeMapRow(map).content == MapContent::kId; }
bool readsHighAttributes(BakeMap map) { return (bakeMapRow(map).highNeeds & ~kNeedsBounds) != 0; }

constexpr bool rowsInEnumOrder() {
    for (size_t i = 0; i < std::size(kTable); ++i)
        if (size_t(kTable[i].map) != i) return false;
    return std::size(kTable) == size_t(BakeMap::kOcclusion) + 1;
}
static_assert(rowsInEnumOrder(), "one row per map, in the order of BakeMap");

} // namespace meso
