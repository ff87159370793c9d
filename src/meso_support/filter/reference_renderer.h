// The CPU reference renderer of the normal-filtering comparison (bench_normal_filtering):
// every normal-map filtering method of src/meso/filter/ shaded on the CPU against supersampled
// ground truth, independent of OpenGL, so its figures hold on any machine and are the
// yardstick for the GPU techniques.
//
// Scenes: a glossy bumpy plane receding to the horizon, and a unit sphere seen orthographically.
// Methods: conventional mip-mapping (box chain, renormalized), Toksvig, LEAN, vMF with 1 and 4
// lobes (Han et al. 2007), texture-space lighting; each sampled with 16x anisotropic trilinear
// taps at the pixel centre, OpenGL's level of detail. Truth: every pixel lit with n × n jittered
// full-resolution samples over its footprint (n = 2 sqrt(texels per pixel), clamped), averaged.
// Radiance is linear, one channel: diffuse cosine plus a normalized Blinn-Phong NDF / 4 times
// the geometric cosine.
#pragma once

#include <meso/core/image.h>
#include <meso/filter/normal_mips.h>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace meso::reference {

using glm::dvec3;

struct Material {
    double diffuse = 0.08;
    double specular = 0.25;
    double exponent = 256; // Blinn-Phong
};

// The bumpy material: meso's wave normal map (meso_support/filter/wave_normals.h), the one
// `meso bench normal-filtering` draws on the GPU.
DecodedNormals bumpNormals(int width, int height, int minCycles, int maxCycles, uint32_t seed);

// Radiance of a surface point in its tangent space: diffuse cosine with the shading normal,
// specular D(h) / 4 times the geometric cosine l.z (z is the geometric normal).
double radiance(const Material& m, double diffuseCosine, double ndf, const dvec3& l);
// The same for one shading normal n: D is the normalized Blinn-Phong NDF about n.
double shadeNormal(const Material& m, const dvec3& n, const dvec3& l, const dvec3& h);

// A camera ray's hit: texture coordinates and the tangent frame, world space.
struct Hit {
    bool ok = false;
    double s = 0, t = 0; // texture coordinates in texture units (one tile = 1)
    dvec3 tangent, bitangent, normal, view;
    dvec3 position;
};

// A camera ray per (sub)pixel, hitting the surface at texture coordinates with a tangent frame.
struct Scene {
    std::string name;
    int width = 0, height = 0;
    bool repeatV = true;
    dvec3 light;
    std::function<Hit(double px, double py)> cast;    // pixel coordinates, y down
    std::function<Hit(double s, double t)> surfaceAt; // for texture-space lighting
    double textureSpan = 1;                           // texture-space atlas size in tiles
};

// The plane z = 0 seen from 0.15 above at 20° pitch, 40° vertical field of view, one 512-texel
// tile per 0.5 units (about one texel per pixel at the bottom), to the horizon.
Scene planeScene(int width, int height);
// A unit sphere seen by an orthographic camera along −z, `pixelsAcross` pixels wide; the map
// wraps once around (u = φ / 2π) and from pole to pole (v = θ / π).
Scene sphereScene(int pixelsAcross);

enum class Method { kNaive, kToksvig, kLean, kVmf1, kVmf4, kTextureSpace };
inline constexpr Method kMethods[] = {Method::kNaive, Method::kToksvig, Method::kLean,
                                      Method::kVmf1,  Method::kVmf4,    Method::kTextureSpace};
const char* methodName(Method m);
// Bytes per texel as half floats (2 bytes a channel), whole chain (× 4/3).
double bytesPerTexel(Method m);

// Every method's chain of one normal map.
struct Chains {
    NormalMipChain box, toksvig, lean, vmf1, vmf4;
    DecodedNormals normals;
    Image levelZero; // decoded normals as an image, for bilinear truth samples
};
Chains buildChains(const DecodedNormals& normals);

inline constexpr int kMaxProbes = 16;

// A pixel's footprint in the texture, and the taps OpenGL's 16x anisotropic filter takes.
struct Footprint {
    double lod = 0;         // of each anisotropic probe: log2(max(minor, major / kMaxProbes))
    int probes = 1;         // probes along the major axis (OpenGL's anisotropic filtering, 16×)
    glm::dvec2 major{0, 0}; // major axis of the footprint in texture units (one tile = 1)
    double texels = 0;      // texels per pixel (area of the parallelogram)
    bool interior = false;
};

// The footprint of every pixel of `scene` in a texW × texH texture, row by row.
std::vector<Footprint> footprints(const Scene& scene, int texW, int texH);

// Samples per axis of the truth: n = 2 sqrt(texels per pixel) clamped to [min, max].
struct TruthSampling {
    int minPerAxis = 2;
    int maxPerAxis = 32;
};

// The truth: each pixel the mean radiance of n × n jittered full-resolution samples.
Image renderTruth(const Scene& scene, const Chains& c, const Material& m,
                  const std::vector<Footprint>& fp, const TruthSampling& sampling = {});
// One method (not texture-space) shaded at each pixel centre through its footprint.
Image renderFiltered(Method method, const Scene& scene, const Chains& c, const Material& m,
                     const std::vector<Footprint>& fp);
// Texture-space lighting: the atlas lit texel by texel, mip-mapped, sampled.
Image renderTextureSpace(const Scene& scene, const Chains& c, const Material& m,
                         const std::vector<Footprint>& fp);
// renderTextureSpace or renderFiltered, by method.
Image renderCpu(Method method, const Scene& scene, const Chains& c, const Material& m,
                const std::vector<Footprint>& fp);

// A range of texels per pixel, [lo, hi).
struct Bucket {
    std::string label;
    double lo, hi; // texels per pixel
};

// RMSE of `a` against `truth` over interior pixels whose texels per pixel fall in [lo, hi)
// (on the plane, only inside the texture-space atlas); `count` gets the pixel count.
double rmse(const Image& a, const Image& truth, const std::vector<Footprint>& fp, double lo,
            double hi, const Scene& scene, size_t& count);

} // namespace meso::reference
