// Factories of the techniques, one per file in this folder; technique_registry.cpp lists them.
#pragma once

#include <meso/render/technique.h>

#include <memory>

namespace meso::render {

std::unique_ptr<Technique> makeGouraudTechnique();
std::unique_ptr<Technique> makePhongTechnique();
std::unique_ptr<Technique> makePhongFragmentTechnique();
std::unique_ptr<Technique> makeBumpTechnique();
std::unique_ptr<Technique> makeNormalTechnique();
std::unique_ptr<Technique> makeNormalWorldTechnique();
std::unique_ptr<Technique> makeArbLegacyTechnique();
std::unique_ptr<Technique> makeDebugNormalsTechnique();
std::unique_ptr<Technique> makeDebugTangentsTechnique();
std::unique_ptr<Technique> makeDebugUvTechnique();
std::unique_ptr<Technique> makeDebugSeamsTechnique();
std::unique_ptr<Technique> makeToksvigTechnique();
std::unique_ptr<Technique> makeLeanTechnique();
std::unique_ptr<Technique> makeVmfTechnique();
std::unique_ptr<Technique> makeSupersampledTechnique();
std::unique_ptr<Technique> makeTextureSpaceTechnique();

} // namespace meso::render
