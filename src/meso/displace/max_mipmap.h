// Maximum mipmap of a height field (Tevs, Ihrke, Seidel, "Maximum Mipmaps for Fast, Accurate, and
// Scalable Dynamic Height Field Rendering", I3D 2008; the quadtree of Cohen & Shaked 1993 and
// Oh et al. 2006). Level 0 holds, for each bilinear cell of height_field.h, the maximum of its
// four corner heights, which bounds the bilinear patch from above (a bilinear patch lies within
// the range of its corners). Level k + 1 holds the maximum of the 2 × 2 level-k nodes below it,
// so every node bounds the whole surface above its footprint and a ray that stays above a node's
// maximum cannot hit anything inside it: the hierarchical march skips the node in one step.
#pragma once

#include <meso/displace/height_field.h>

#include <vector>

namespace meso {

struct MaxMipmap {
    // levels[0] is width × height (one value per cell), levels[k] is
    // ceil(width / 2^k) × ceil(height / 2^k), the last level 1 × 1; single channel.
    std::vector<Image> levels;

    int levelCount() const { return int(levels.size()); }
};

// Builds the maximum mipmap of `field` (the cell corners wrap or clamp as the field does). A
// node at an odd edge of a non-power-of-two level covers only the children that exist.
// Deterministic at any thread count (each value is a max, computed independently).
MaxMipmap buildMaxMipmap(const HeightField& field);

} // namespace meso
