// Height from a tangent-space normal map: the least-squares integration of the gradient field
// the normals imply, g = (−n_x/n_z, ∓n_y/n_z) (sign by green convention, height2normal's
// inverse).
//
// Both methods solve the discrete Poisson equation ∇²h = ∇·g on the 5-point stencil, with the
// gradient averaged onto texel faces (so the result is the h whose face differences best match
// g in the least-squares sense):
//   kFourier: periodic boundaries, solved in the Fourier domain (Frankot & Chellappa, "A method
//             for enforcing integrability in shape from shading algorithms", IEEE PAMI 10(4),
//             1988, with the discrete Laplacian's eigenvalues in place of −(u² + v²)). For
//             tileable maps; any width and height (FFTW handles odd and non-square sizes).
//   kPoisson: Neumann boundaries (zero flux across the border), solved exactly with the
//             discrete cosine transform (Simchony, Chellappa, Shao, "Direct analytical methods
//             for solving Poisson equations in computer vision problems", IEEE PAMI 12(5),
//             1990). For non-tileable maps.
// On a gradient taken by central differences the solve returns h filtered by cos²(ω/2) per axis:
// exact for smooth fields, attenuating only detail near the Nyquist frequency.
#pragma once

#include <meso/core/image.h>
#include <meso/maps/normal_map_detect.h>

#include <optional>
#include <string_view>

namespace meso {

enum class Integration { kFourier, kPoisson };

struct NormalToHeightSettings {
    Integration method = Integration::kFourier;
    GreenConvention green = GreenConvention::kOpenGl; // kUnknown counts as OpenGL
    // Slopes are clamped to ±maxSlope (texels of height per texel), so that normals at or below
    // the horizon (n_z ≤ 0) give a finite gradient.
    double maxSlope = 16.0;
};

struct IntegratedHeight {
    Image heightTexels;     // one channel, mean zero, in texels (the inverse of heightScale)
    double gradientRms = 0; // RMS |g| of the input gradient field
    double curlRms = 0; // RMS of ∂g_y/∂x − ∂g_x/∂y (central differences): 0 if integrable
    double integrability = 0;  // curlRms / gradientRms (0 when the map is flat)
    double fitResidualRms = 0; // RMS of (face difference of h − face gradient g) after the solve
};

// Integrates unit normals (three channels). Deterministic at any thread count. A 1×1 map
// integrates to 0.
IntegratedHeight integrateNormals(const Image& normals, const NormalToHeightSettings& settings);

// Mean curl magnitude measures (RMS curl / RMS gradient) of the gradient field implied by
// `normals` under the given green convention; the basis of guessNormalMap's green guess.
double integrabilityResidual(const Image& normals, GreenConvention green, bool periodic);

std::optional<Integration> parseIntegration(std::string_view name);
const char* toString(Integration method);

} // namespace meso
