// The kinds of option that belong to jobs alone (the others are the modules' own enums, such
// as GreenConvention or BlockFormat); their names are in jobs/option_names.h.
#pragma once

namespace meso {

// The space of a normal map a job writes.
enum class MapSpace { kTangent, kObject };
// How ASTC holds a tangent-space map: x in RGB and y in alpha (Unreal's and Unity's), or x in
// R and y in G.
enum class AstcNormalLayout { kXxxy, kRg };
// What a converted map is, for outputs that hold both kinds (bc4, bc7, ASTC).
enum class ConvertContent { kAuto, kNormal, kTexture };
// What a mip chain filters: a tangent-space normal map, sRGB colour, or data as stored.
enum class MipContent { kNormal, kColor, kData };
// Bake groups by part name: none (every low part hits every high part) or name.
enum class BakeMatch { kNone, kName };

} // namespace meso
