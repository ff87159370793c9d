// Procedural height maps that exercise inverse-displacement methods where they fail: smooth
// bumps (the easy case), a sharp step (a vertical wall, where linear searches overshoot), thin
// spikes (features narrower than a linear step, which linear searches miss) and a brick/rock
// pattern (mortar grooves plus noise, like real assets). Heights are linear in [0, 1]: 1 is the
// top of the layer, 0 its bottom, in the convention of height_field.h.
#pragma once

#include <meso/core/image.h>

#include <optional>
#include <string>
#include <vector>

namespace meso {

enum class TestHeightMap {
    kSmoothBumps, // sum of cosine bumps, 4 × 4 per tile, periodic, heights in [0, 1]
    kStep,        // 0 for texel columns x < width / 2, 1 from there on (and 0 again past 7/8)
    kSpikes,      // cones 1.5 texels in radius on an 8 × 8 lattice over a floor at 0
    kBricks,      // running-bond bricks at 0.8–1.0 with value noise, mortar grooves at 0.2
};

// The names used on the command line and in tables: "bumps", "step", "spikes", "bricks".
const std::vector<std::string>& testHeightMapNames();
std::optional<TestHeightMap> testHeightMapFromName(const std::string& name);
const char* testHeightMapName(TestHeightMap kind);

// A single-channel size × size map of the given kind (size ≥ 8). All are periodic, so they tile
// with repeat wrapping; the same call always gives the same bytes.
Image makeTestHeightMap(TestHeightMap kind, int size);

} // namespace meso
