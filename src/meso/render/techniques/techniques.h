// Factories of the techniques, one per file in this folder; technique_registry.cpp lists them.
#pragma once

#include <meso/render/technique.h>

#include <memory>
#include <string>

namespace meso::render {

std::unique_ptr<Technique> makeGouraudTechnique();
std::unique_ptr<Technique> makePhongTechnique();
std::unique_ptr<Technique> makePhongFragmentTechnique();
std::unique_ptr<Technique> makeBumpTechnique();
std::unique_ptr<Technique> makeNormalTechnique();
std::unique_ptr<Technique> makeNormalTangentLightTechnique();
std::unique_ptr<Technique> makeArbLegacyTechnique();
std::unique_ptr<Technique> makeNvCombinersTechnique();
std::unique_ptr<Technique> makeDebugNormalsTechnique();
std::unique_ptr<Technique> makeDebugTangentsTechnique();
std::unique_ptr<Technique> makeDebugUvTechnique();
std::unique_ptr<Technique> makeDebugSeamsTechnique();
// displacement.cpp
// Step budgets the displacement techniques accept without a warning (checkInput clamps the
// step parameters into this range).
inline constexpr int kMinStepCount = 1;
inline constexpr int kMaxStepCount = 1024;
std::unique_ptr<Technique> makeGroundTruthTechnique();
std::unique_ptr<Technique> makeParallaxTechnique();
std::unique_ptr<Technique> makeSteepTechnique();
std::unique_ptr<Technique> makePomTechnique();
std::unique_ptr<Technique> makeReliefTechnique();
std::unique_ptr<Technique> makeMaxMipTechnique();
std::unique_ptr<Technique> makeTessellationTechnique();
std::unique_ptr<Technique> makeShellTechnique();
// The fetch-counting variant of a per-pixel displacement technique (parallax, steep, pom,
// relief, maxmip) for the benchmark: each texture fetch of its march increments the atomic
// counter bound at kCounterFetches. nullptr for other names. Not in the registry.
std::unique_ptr<Technique> makeFetchCountingTechnique(const std::string& name);
// normal_filtering.cpp: the baseline (box) and the filtered techniques, and the truth.
std::unique_ptr<Technique> makeBoxTechnique();
std::unique_ptr<Technique> makeToksvigTechnique();
std::unique_ptr<Technique> makeLeanTechnique();
std::unique_ptr<Technique> makeVmfTechnique();
std::unique_ptr<Technique> makeSupersampledTechnique();
std::unique_ptr<Technique> makeDebugFootprintTechnique();
std::unique_ptr<Technique> makeTextureSpaceTechnique();
// The LOD bias that the techniques sampling through shaders/normal_filtering/footprint.glsl share
// (box, toksvig, lean, vmf, texture-space).
TechniqueParameter lodBiasParameter();

} // namespace meso::render
