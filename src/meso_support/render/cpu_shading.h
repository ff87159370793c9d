// The lighting model of shaders/lib/lighting.glsl evaluated on the CPU, term for term, so
// tests can compare rendered pixels with a per-pixel CPU evaluation (and so the model is
// written down once more in plain C++): point light with attenuation 1 / (c + l d + q d²),
// Lambert diffuse, Blinn-Phong (N·H) or Phong (R·V) lobe with exponent max(shininess · gloss, 1),
// no highlight where N·L ≤ 0.
#pragma once

#include <meso/render/bindings.h>

#include <glm/glm.hpp>

namespace meso::render {

// n, l, v: unit normal, unit direction to the light, unit direction to the eye, in any one
// space. distance: to the light, in world units. Returns linear RGB.
glm::vec3 shadeCpu(const glm::vec3& n, const glm::vec3& l, const glm::vec3& v,
                   const glm::vec3& albedo, float gloss, float distance, const FrameBlock& frame,
                   const MaterialBlock& material);

} // namespace meso::render
