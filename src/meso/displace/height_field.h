// The height field every inverse-displacement method in meso intersects, stated once so the CPU
// reference (height_march.h) and the GLSL (shaders/displace/lib/) agree to the texel.
//
// Texel space: x to the right, y down the rows (row 0 is the image's top row), texel (i, j)
// has its centre at (i + 0.5, j + 0.5); uv = (x / W, 1 - y / H) (mesh.h's v-up convention).
// Tangent space: +x along +u, +y along +v, +z out of the surface, so texel y runs along -v.
//
// The layer: the mesh surface is the top of the layer (depth 0, height 1); height h in [0, 1]
// lies at depth 1 - h, i.e. (1 - h) · heightScale mesh units below the mesh surface along the
// normal. The surface between texel centres is the bilinear interpolation of the four nearest
// centres (what GL_LINEAR sampling returns), so "cell" (i, j) is the bilinear patch between the
// centres of texels (i, j) and (i + 1, j + 1), spanning x in [i + 0.5, i + 1.5].
#pragma once

#include <meso/core/image.h>

#include <glm/glm.hpp>

namespace meso {

// How the surface continues past the image's edges: repeat (GL_REPEAT, the default for tiling
// material maps) or clamp (GL_CLAMP_TO_EDGE).
enum class HeightWrap { kRepeat, kClamp };

// A height map (channel 0 of `heights`, linear [0, 1]) and its wrapping. Does not own the image.
struct HeightField {
    const Image* heights = nullptr;
    HeightWrap wrap = HeightWrap::kRepeat;

    int width() const { return heights->width(); }
    int height() const { return heights->height(); }
    // Texel (i, j)'s height, with i and j wrapped or clamped into the image.
    float texel(int i, int j) const;
    // The bilinear surface at continuous texel coordinates (GL_LINEAR semantics).
    float sample(glm::vec2 texelPosition) const;
    // Depth below the top of the layer, 1 - sample().
    float depth(glm::vec2 texelPosition) const { return 1.0f - sample(texelPosition); }
};

// A straight view ray through the layer. It enters the top (depth 0) at `entryTexels` and moves
// `slopeTexelsPerDepth` texels sideways per unit of depth, so at depth d it is at
// entryTexels + d · slopeTexelsPerDepth. `cosTheta` is the cosine between the ray and the
// surface normal, kept for offset limiting and for the adaptive step count.
struct LayerRay {
    glm::vec2 entryTexels{0.0f};
    glm::vec2 slopeTexelsPerDepth{0.0f};
    float cosTheta = 1.0f;

    glm::vec2 at(float depth) const { return entryTexels + depth * slopeTexelsPerDepth; }
};

// The ray seen from an eye in direction `towardEyeTangent` (tangent space, z > 0, any length),
// entering at `entryTexels`, over a layer `heightScaleTexels` deep (the height scale in mesh units
// divided by the mesh-unit size of one texel along the surface). Divides by z, as the march
// needs the ray's offset per unit depth: the reason parallax without offset limiting blows up
// at grazing angles. z is clamped to ≥ 1e-3.
LayerRay layerRayFromTangent(glm::vec2 entryTexels, glm::vec3 towardEyeTangent,
                             float heightScaleTexels);

} // namespace meso
