// What the displacement techniques need from the user, checked once before any GL work, so that
// `meso render`, the viewer and `meso bench inverse-displacement` reject bad input with the same
// messages: a height map missing, a non-positive height scale, a step count of zero or absurdly
// large (clamped, with a warning), a mesh without normals for shell or tessellation.
#pragma once

#include <meso/core/result.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace meso {

enum class DisplaceTechnique {
    kGroundTruth,  // the height field as a dense displaced mesh (ground_truth_mesh.h)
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

// Step budgets accepted without a warning; values outside are clamped into this range.
constexpr int kMinStepCount = 1;
constexpr int kMaxStepCount = 1024;

struct DisplaceOptions {
    std::string heightMapPath;          // empty: no height map given
    float heightScaleMeshUnits = 0.05f; // depth of the layer along the normal
    int minSteps = 32;                  // the lecture's 32–128 adaptive range
    int maxSteps = 128;
    int binarySteps = 6;   // relief's refinement
    int shadowSteps = 32;  // the march towards the light
    float lodDistance = 0; // mesh units from the eye where the fade to bump mapping ends; 0: off
};

// Checks `options` for `technique`. Errors (exit code input): no height map, height scale ≤ 0 or
// not finite, a mesh without normals for shell or tessellation (`meshPath` names the mesh).
// Step counts outside [kMinStepCount, kMaxStepCount] and minSteps > maxSteps are clamped in
// place, each with one line appended to `warnings`.
Status checkDisplaceOptions(DisplaceTechnique technique, DisplaceOptions& options,
                            bool meshHasNormals, const std::string& meshPath,
                            std::vector<std::string>& warnings);

// The renderer's form of the same checks, on `meso render --param` values by name: a height
// scale that is not positive is an error (exit code usage); "min-steps", "max-steps",
// "binary-steps" and "shadow-steps" outside [kMinStepCount, kMaxStepCount] (binary-steps:
// [0, 32]) are clamped in place with one warning each.
Status checkDisplaceParameters(DisplaceTechnique technique, std::map<std::string, float>& values,
                               float heightScaleMeshUnits, std::vector<std::string>& warnings);

// The mesh check alone, for callers that load the mesh later: shell and tessellation extrude
// along the vertex normals, so a mesh without them is an input error naming `meshPath`.
Status checkDisplaceMesh(DisplaceTechnique technique, bool meshHasNormals,
                         const std::string& meshPath);

} // namespace meso
