// The displacement techniques by name, for the code that evaluates and tabulates them (the
// CPU reference evaluation and `meso bench inverse-displacement`). The renderer's techniques
// themselves, with their input checks, are src/meso/render/techniques/displacement.cpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace meso {

enum class DisplaceTechnique {
    kGroundTruth,  // the height field as dense displaced geometry (ground_truth_mesh.h)
    kParallax,     // one fetch, offset limiting
    kSteep,        // linear march through layers
    kPom,          // linear march + secant with the piecewise-linear profile
    kRelief,       // linear march + binary search
    kMaxMip,       // exact hierarchical march over the maximum mipmap (Tevs et al. 2008)
    kTessellation, // hardware tessellation displacing real vertices
    kShell,        // prisms extruded from each triangle, marched inside (Wang et al. 2004)
};

// "ground-truth", "parallax", "steep", "pom", "relief", "maxmip", "tessellation", "shell".
const std::vector<std::string>& displaceTechniqueNames();
std::optional<DisplaceTechnique> displaceTechniqueFromName(const std::string& name);
const char* displaceTechniqueName(DisplaceTechnique technique);
// True for the per-pixel marchers, which take step budgets (steep, pom, relief, maxmip, shell).
bool usesSteps(DisplaceTechnique technique);

} // namespace meso
