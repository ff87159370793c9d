// Mip chains of tangent-space normal maps that keep what averaging destroys: a mip-mapped normal
// map averages normals before lighting and so turns distant bumpy gloss into a mirror. Each
// method below stores, per texel and level, a description of the distribution of the level-0
// normals the texel covers, which the shading formulas of filtered_lobes.h turn into a wider lobe.
//
//   box      the conventional chain: average, renormalize (the distribution is lost).
//   toksvig  the unnormalized average N̄, whose length gives the spread (Toksvig 2005).
//   lean     first and second moments of the slopes, an anisotropic Gaussian
//            (Olano & Baker 2010).
//   vmf      1–4 von Mises–Fisher lobes per texel (Han et al. 2007): one lobe is the ML fit of
//            the mean vector, several are fitted by EM to the level-0 normals under the texel.
//
// Toksvig, LEAN and one-lobe vMF statistics are linear in the normals, so each level is the
// area-weighted average (mip_pyramid.h) of the level above: a mip of the statistics equals the
// statistics of the covered normals. Mixtures are not linear and are refitted per level.
#pragma once

#include <meso/core/image.h>
#include <meso/core/result.h>
#include <meso/filter/vmf.h>

#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <vector>

namespace meso {

enum class MipMethod { kBox, kToksvig, kLean, kVmf };

const char* toString(MipMethod method);
std::optional<MipMethod> parseMipMethod(const std::string& name);

// The unit normals of a map, decoded n = 2c − 1 (two-channel maps rebuild z ≥ 0), with what had
// to be repaired. Texels whose decoded length is off 1 by more than kUnitTolerance are counted
// as off the unit sphere (8-bit quantization stays well inside it); every texel is renormalized;
// zero-length ones become +Z.
inline constexpr double kUnitTolerance = 0.02;
struct DecodedNormals {
    int width = 0;
    int height = 0;
    std::vector<glm::vec3> normals; // row-major, row 0 at the top, unit length
    size_t offSphere = 0;           // texels off the unit sphere (zero-length ones included)
    size_t zeroLength = 0;          // texels with length < 1e-6, replaced by +Z
    double offSphereShare() const {
        return normals.empty() ? 0 : double(offSphere) / double(normals.size());
    }
};

// Decodes `map`. An input error (naming `path`) if it has fewer than two channels.
Result<DecodedNormals> decodeNormalMap(const Image& map, const std::string& path);

struct NormalMipOptions {
    MipMethod method = MipMethod::kBox;
    int lobes = 1;            // vmf only: 1..4
    int emIterations = 12;    // EM steps per texel for vmf with lobes > 1
    int maxFitSamples = 4096; // cap on level-0 normals one texel's EM sees (stratified, jittered)
    double baseRoughness = 0; // the material's own perceptual roughness, for the roughness chain
};

// One texture of a chain: every level, and how to read its channels.
struct MipTexture {
    std::string suffix;        // "" for the first texture; appended to the file stem for the others
    std::string layout;        // what the channels hold, written to the files' metadata
    bool signedValues = false; // raw signed, unbounded values (needs a float file format)
    std::vector<Image> levels;
};

struct NormalMipChain {
    MipMethod method = MipMethod::kBox;
    int lobes = 1;
    std::vector<MipTexture> textures;
    // Perceptual (glTF) roughness per level, one channel: sqrt(α) with α² = α₀² + 2σ², σ² the
    // per-axis slope variance of the texel's normals (Toksvig's (1 − |N̄|) / |N̄| for box,
    // toksvig and vmf; LEAN's (Σxx + Σyy) / 2), α₀ = baseRoughness², clamped to [0, 1].
    std::vector<Image> roughness;
};

// Channel layouts:
//   box      texture 0 RGB = 0.5 + 0.5 n̂ (unit normal)
//   toksvig  texture 0 RGB = 0.5 + 0.5 N̄ (unnormalized average, |N̄| ≤ 1)
//   lean     texture 0 RGBA = E[bx], E[by], E[bx²], E[by²]; texture "_moments_xy" R = E[bx by]
//            with b = (n.x, n.y) / n.z (raw values)
//   vmf      texture j (suffix "" for j = 0, "_lobe<j>" after) RGBA = 0.5 + 0.5 r μ, α; lobes
//            sorted by decreasing weight, unused ones α = 0
// Level sizes follow mipLevelSize (any width and height, not only powers of two). Rows of each
// level run in parallel with a fixed grain: the same bytes at any thread count. Shows a
// Progress bar over all texels of all levels.
NormalMipChain buildNormalMips(const DecodedNormals& normals, const NormalMipOptions& options);

// The lobes stored in texel (x, y) of level `level` of a vmf chain.
std::vector<VmfLobe> vmfLobesAt(const NormalMipChain& chain, int level, int x, int y);

} // namespace meso
