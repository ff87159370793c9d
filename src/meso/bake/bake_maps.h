// The bake maps, one row each: what every part of meso needs to know of a map (its name and
// channels, what its texels hold, how padding blends them, the bits its file needs, what it reads
// of the high mesh, its help line, and how a texel's values become its channels). The baker, the
// writer, the job's fields, `meso bake --help` and docs/USAGE.md's map table all read this
// table, so a new map is one row here and, where it reads something new, one value in
// TexelValues.
#pragma once

#include <meso/bake/padding.h>

#include <glm/glm.hpp>

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace meso {

enum class BakeMap {
    kNormal,           // tangent space, RGB = 0.5·n + 0.5, +Y green (flip for DirectX on write)
    kObjectNormal,     // object space, RGB = 0.5·n + 0.5
    kHeight,           // signed height normalized to [0, 1] over the hit texels (range returned)
    kDisplacement,     // signed height in mesh units (float)
    kAmbientOcclusion, // 1 = open, 0 = fully occluded, from cosine-weighted rays off the high mesh
    kMissMask,         // share of a covered texel's samples whose ray hit nothing (0 elsewhere)
    kCurvature,        // 0.5 + 0.5·H·curvatureScale: mean curvature H of the high surface
    kThickness,        // mean inward depth (secondary_rays.h) / thicknessDistance, in [0, 1]
    kBentNormal,       // mean open direction of the occlusion rays, encoded as kNormal (or object)
    kPosition,         // object-space hit position, (p - min) / (max - min) over the high bounds
    kMaterialId,       // palette colour of the hit's material (linear; sRGB), never blended
    kPartId,           // palette colour of the hit's part (linear; sRGB), never blended
    kVertexColor,      // the high mesh's interpolated vertex colour (linear; written as sRGB)
    kBaseColor,        // material factor × base-colour texture at the hit's UV (linear; sRGB)
    kRoughness,        // the hit material's perceptual roughness (glTF's), factor × texture
    kMetallic,         // the hit material's metalness, factor × texture
    kEmissive,         // the hit material's emission, factor × texture (linear; sRGB, clamped)
    kOpacity,          // the hit material's alpha: base colour alpha (glTF) or d × map_d (OBJ)
    kOcclusion,        // the hit material's own occlusion texture (glTF's), not traced
};

// What a map's texels hold, which decides how they are written and padded.
enum class MapContent {
    kData,  // values as stored (8-bit files dithered)
    kColor, // linear colour, written sRGB-encoded to integer files (rounded, not dithered)
    kId,    // palette colours (linear, written sRGB-encoded), never blended
};

// What a map reads of the high mesh beyond its ray scene (high_attributes.h).
enum HighNeed : unsigned {
    kNeedsNothing = 0,
    kNeedsCurvature = 1u << 0,    // per-vertex mean curvature
    kNeedsVertexColors = 1u << 1, // the first colour set
    kNeedsParts = 1u << 2,        // part names
    kNeedsMaterials = 1u << 3,    // materials and their textures
    kNeedsBounds = 1u << 4,       // the whole high mesh's bounds (a group's scene holds a part)
};
// (Unit-vector maps also read the high's normal textures where its materials have them:
// bake_job.cpp loads them then.)

// What one covered texel holds before its maps encode it: the mean over its samples' hits (ids:
// the most common), or the low surface's own values where every sample missed.
struct TexelValues {
    glm::vec3 tangentNormal{0, 0, 1}, objectNormal{0.0f}, bentNormal{0, 0, 1};
    float height = 0, ao = 1, missShare = 0, curvature = 0, thickness = 0;
    glm::vec3 position{0.0f}, vertexColor{0.0f}, baseColor{0.0f};
    glm::vec3 materialColor{0.0f}, partColor{0.0f};
    float roughness = 0, metallic = 0, opacity = 0, occlusion = 0;
    glm::vec3 emissive{0.0f};
};

// The scales texel encoders apply (BakeOptions' mesh units).
struct TexelScales {
    float curvatureMeshUnits = 0.01f;
    float thicknessMeshUnits = 1;
};

struct BakeMapRow {
    BakeMap map;
    const char* name; // as --map takes it
    int channels;
    MapContent content;
    PadBlend pad;
    int minimumBits;    // of integer files: 8, or 16 (position maps); 32 means floats only
    unsigned highNeeds; // HighNeed flags
    bool unitVectors;   // texels are encoded unit vectors (normal maps, bent normals)
    const char* help;   // one line for --help and the docs
    void (*encode)(const TexelValues& values, const TexelScales& scales, float* texel);
};

// Every map, in the order of BakeMap.
std::span<const BakeMapRow> bakeMapTable();
const BakeMapRow& bakeMapRow(BakeMap map);
// The map --map names `name`, if any.
std::optional<BakeMap> parseBakeMap(std::string_view name);

// The table as Markdown (name, channels, content, file bits, what it reads, what it holds):
// what `meso bake --list-maps` prints and docs/USAGE.md holds.
std::string bakeMapsMarkdown();

// Shorthands for the table's columns.
const char* toString(BakeMap map);
int channelCount(BakeMap map);
// Maps whose texels hold colour (written sRGB-encoded to integer files), ids among them.
bool isColorMap(BakeMap map);
// Maps of ids (padded and sampled without blending).
bool isIdMap(BakeMap map);
// Maps that read HighAttributes at a hit (every need but the bounds).
bool readsHighAttributes(BakeMap map);

} // namespace meso
