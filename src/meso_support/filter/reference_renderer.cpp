#include <meso_support/filter/reference_renderer.h>

#include <meso/core/parallel.h>
#include <meso/filter/filtered_lobes.h>
#include <meso/filter/mip_pyramid.h>
#include <meso_support/filter/wave_normals.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace meso::reference {

using glm::dvec3;

// The bumpy material: meso's wave normal map (src/meso_support/filter/wave_normals.h), the one
// `meso bench normal-filtering` draws on the GPU.
DecodedNormals bumpNormals(int width, int height, int minCycles, int maxCycles, uint32_t seed) {
    WaveNormalOptions o;
    o.width = width, o.height = height, o.minCycles = minCycles, o.maxCycles = maxCycles;
    o.seed = seed;
    return waveNormalMap(o);
}

// Radiance of a surface point in its tangent space: diffuse cosine with the shading normal n,
// specular D(h) / 4 times the geometric cosine (z is the geometric normal).
double radiance(const Material& m, double diffuseCosine, double ndf, const dvec3& l) {
    return m.diffuse * std::max(0.0, diffuseCosine) + m.specular * ndf * std::max(0.0, l.z) / 4;
}

double shadeNormal(const Material& m, const dvec3& n, const dvec3& l, const dvec3& h) {
    return radiance(m, glm::dot(n, l), blinnPhongNdf(n, m.exponent, h), l);
}

// ---------------------------------------------------------------------------------------------
// Texture sampling: bilinear per level, linear between levels (trilinear), u repeating, v
// repeating (plane) or clamped (sphere).

namespace {

using TapVisitor = std::function<void(int level, int x, int y, float weight)>;

// The texels a bilinear lookup of `image` (level `level`) at (s, t) reads, with their weights.
void bilinearTaps(const Image& image, int level, double s, double t, bool repeatV, float scale,
                  const TapVisitor& visit) {
    const int w = image.width(), h = image.height();
    const double x = s * w - 0.5, y = t * h - 0.5;
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    auto wrap = [](int i, int n) { return ((i % n) + n) % n; };
    auto row = [&](int i) { return repeatV ? wrap(i, h) : std::clamp(i, 0, h - 1); };
    const int xs[2] = {wrap(x0, w), wrap(x0 + 1, w)}, ys[2] = {row(y0), row(y0 + 1)};
    const double wx[2] = {1 - fx, fx}, wy[2] = {1 - fy, fy};
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) visit(level, xs[i], ys[j], scale * float(wx[i] * wy[j]));
}

// Anisotropic trilinear filtering as GPUs do it: `probes` trilinear lookups spread along the
// footprint's major axis (texture units), averaged; calls `visit` for every texel read.
void anisotropicTaps(const std::vector<Image>& levels, double s, double t, glm::dvec2 major,
                     int probes, double lod, bool repeatV, const TapVisitor& visit) {
    const double maxLod = double(levels.size() - 1);
    lod = std::clamp(lod, 0.0, maxLod);
    const int l0 = int(std::floor(lod)), l1 = std::min(l0 + 1, int(maxLod));
    const float f = float(lod - l0);
    for (int i = 0; i < probes; ++i) {
        const double offset = (i + 0.5) / probes - 0.5;
        double ps = s + offset * major.x, pt = t + offset * major.y;
        ps -= std::floor(ps);
        pt = repeatV ? pt - std::floor(pt) : std::clamp(pt, 0.0, 1.0);
        bilinearTaps(levels[size_t(l0)], l0, ps, pt, repeatV, (1 - f) / float(probes), visit);
        if (f > 0) bilinearTaps(levels[size_t(l1)], l1, ps, pt, repeatV, f / float(probes), visit);
    }
}

// The filtered value of a linear quantity (normals, moments, radiance).
void anisotropic(const std::vector<Image>& levels, double s, double t, glm::dvec2 major, int probes,
                 double lod, bool repeatV, float* out) {
    const int c = levels[0].channels();
    for (int k = 0; k < c; ++k) out[k] = 0;
    anisotropicTaps(levels, s, t, major, probes, lod, repeatV,
                    [&](int level, int x, int y, float w) {
                        const float* p = levels[size_t(level)].pixel(x, y);
                        for (int k = 0; k < c; ++k) out[k] += w * p[k];
                    });
}

// Bilinear lookup of level 0 only (the truth's full-resolution samples).
void bilinear(const Image& image, double s, double t, bool repeatV, float* out) {
    const int c = image.channels();
    for (int k = 0; k < c; ++k) out[k] = 0;
    bilinearTaps(image, 0, s, t, repeatV, 1.0f, [&](int, int x, int y, float w) {
        const float* p = image.pixel(x, y);
        for (int k = 0; k < c; ++k) out[k] += w * p[k];
    });
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Scenes: a camera ray per (sub)pixel, hitting the surface at texture coordinates with a
// tangent frame.

Scene planeScene(int width, int height) {
    Scene scene;
    scene.name = "plane";
    scene.width = width, scene.height = height;
    scene.light = glm::normalize(dvec3(0.15, 1.0, 0.33)); // low sun ahead: a glint mid-frame
    const dvec3 eye(0.0, 0.0, 0.15);
    const double pitch = 20.0 * std::numbers::pi / 180, vfov = 40.0 * std::numbers::pi / 180;
    const dvec3 forward(0, std::cos(pitch), -std::sin(pitch)), right(1, 0, 0);
    const dvec3 up = glm::cross(right, forward);
    const double tileWorld =
        0.5; // one 512-texel tile per 0.5 units: ~1 texel per pixel at the bottom
    const double tanHalf = std::tan(vfov / 2), aspect = double(width) / height;
    scene.cast = [=](double px, double py) {
        Hit hit;
        const double x = (2 * px / width - 1) * tanHalf * aspect,
                     y = (1 - 2 * py / height) * tanHalf;
        const dvec3 dir = glm::normalize(forward + x * right + y * up);
        if (dir.z >= -1e-6) return hit;
        const double distance = -eye.z / dir.z;
        const dvec3 p = eye + distance * dir;
        if (distance > 40) return hit;
        hit.ok = true;
        hit.position = p;
        hit.s = p.x / tileWorld, hit.t = p.y / tileWorld;
        hit.tangent = {1, 0, 0}, hit.bitangent = {0, 1, 0}, hit.normal = {0, 0, 1};
        hit.view = -dir;
        return hit;
    };
    // Texture-space lighting needs a unique texel per surface point: a 6 × 6-tile atlas over
    // x ∈ [−1.5, 1.5], y ∈ [0, 3], enough for the region the metrics count.
    scene.textureSpan = 6;
    scene.surfaceAt = [=](double s, double t) {
        Hit hit;
        hit.ok = true;
        hit.s = s, hit.t = t;
        hit.position = {(s - 3) * tileWorld, t * tileWorld, 0}; // atlas starts at x = −1.5
        hit.tangent = {1, 0, 0}, hit.bitangent = {0, 1, 0}, hit.normal = {0, 0, 1};
        hit.view = glm::normalize(eye - hit.position);
        return hit;
    };
    return scene;
}

// A unit sphere seen by an orthographic camera along −z, `pixelsAcross` pixels wide; the map
// wraps once around (u = φ / 2π) and from pole to pole (v = θ / π).
Scene sphereScene(int pixelsAcross) {
    Scene scene;
    scene.name = "sphere";
    scene.width = scene.height = pixelsAcross + 4;
    scene.repeatV = false;
    scene.light = glm::normalize(dvec3(-0.45, 0.55, 0.7));
    const double pixel = 2.0 / pixelsAcross, half = scene.width / 2.0;
    auto frame = [](double theta, double phi, Hit& hit) {
        const double st = std::sin(theta), ct = std::cos(theta);
        hit.normal = {st * std::cos(phi), ct, st * std::sin(phi)};
        hit.position = hit.normal;
        hit.tangent = {-std::sin(phi), 0, std::cos(phi)};
        hit.bitangent = {ct * std::cos(phi), -st, ct * std::sin(phi)};
        hit.view = {0, 0, 1};
        hit.s = phi / (2 * std::numbers::pi), hit.t = theta / std::numbers::pi;
        hit.ok = true;
    };
    scene.cast = [=](double px, double py) {
        Hit hit;
        const double x = (px - half) * pixel, y = (half - py) * pixel;
        const double r2 = x * x + y * y;
        if (r2 >= 1) return hit;
        const dvec3 p(x, y, std::sqrt(1 - r2));
        const double theta = std::acos(std::clamp(p.y, -1.0, 1.0));
        double phi = std::atan2(p.z, p.x);
        if (phi < 0) phi += 2 * std::numbers::pi;
        frame(theta, phi, hit);
        return hit;
    };
    scene.textureSpan = 1;
    scene.surfaceAt = [=](double s, double t) {
        Hit hit;
        frame(t * std::numbers::pi, s * 2 * std::numbers::pi, hit);
        return hit;
    };
    return scene;
}

// ---------------------------------------------------------------------------------------------
// Methods.

const char* methodName(Method m) {
    switch (m) {
    case Method::kNaive: return "mip";
    case Method::kToksvig: return "toksvig";
    case Method::kLean: return "lean";
    case Method::kVmf1: return "vmf-1";
    case Method::kVmf4: return "vmf-4";
    case Method::kTextureSpace: return "tex-space";
    }
    return "?";
}

// Bytes per texel as half floats (2 bytes a channel), whole chain (× 4/3).
double bytesPerTexel(Method m) {
    const double chain = 4.0 / 3.0;
    switch (m) {
    case Method::kNaive: return 3 * 2 * chain;        // RGB16F
    case Method::kToksvig: return 3 * 2 * chain;      // RGB16F, unnormalized
    case Method::kLean: return 5 * 2 * chain;         // RGBA16F + R16F
    case Method::kVmf1: return 3 * 2 * chain;         // r mu (weight is 1)
    case Method::kVmf4: return 4 * 4 * 2 * chain;     // 4 × RGBA16F
    case Method::kTextureSpace: return 3 * 2 * chain; // lit RGB16F, relit every frame
    }
    return 0;
}

Chains buildChains(const DecodedNormals& normals) {
    Chains c;
    c.normals = normals;
    auto build = [&](MipMethod method, int lobes) {
        NormalMipOptions o;
        o.method = method, o.lobes = lobes;
        return buildNormalMips(normals, o);
    };
    c.box = build(MipMethod::kBox, 1);
    c.toksvig = build(MipMethod::kToksvig, 1);
    c.lean = build(MipMethod::kLean, 1);
    c.vmf1 = build(MipMethod::kVmf, 1);
    c.vmf4 = build(MipMethod::kVmf, 4);
    c.levelZero = Image(normals.width, normals.height, 3);
    for (size_t i = 0; i < normals.normals.size(); ++i)
        for (int k = 0; k < 3; ++k) c.levelZero.data()[i * 3 + size_t(k)] = normals.normals[i][k];
    return c;
}

// The level of detail OpenGL picks: log2 of the longer screen-space derivative in texels.

namespace {

dvec3 toTangent(const Hit& hit, const dvec3& v) {
    return {glm::dot(v, hit.tangent), glm::dot(v, hit.bitangent), glm::dot(v, hit.normal)};
}

dvec3 decodeVector(const float* p) { return {2.0 * p[0] - 1, 2.0 * p[1] - 1, 2.0 * p[2] - 1}; }

// Shades one pixel-centre hit with a filtered representation at level of detail `lod`.
double shadeFiltered(Method method, const Chains& c, const Material& m, const Hit& hit,
                     const dvec3& light, const Footprint& fp, bool repeatV) {
    const dvec3 l = toTangent(hit, light), v = toTangent(hit, hit.view);
    const dvec3 h = glm::normalize(l + v);
    const double s = hit.s - std::floor(hit.s), t = repeatV ? hit.t - std::floor(hit.t) : hit.t;
    float p[4];
    auto trilinear = [&](const std::vector<Image>& levels, double ss, double tt, float* out) {
        anisotropic(levels, ss, tt, fp.major, fp.probes, fp.lod, repeatV, out);
    };
    switch (method) {
    case Method::kNaive: {
        trilinear(c.box.textures[0].levels, s, t, p);
        const dvec3 n = glm::normalize(decodeVector(p));
        return shadeNormal(m, n, l, h);
    }
    case Method::kToksvig: {
        trilinear(c.toksvig.textures[0].levels, s, t, p);
        const dvec3 average = decodeVector(p);
        return radiance(m, glm::dot(average, l), toksvigNdf(average, m.exponent, h), l);
    }
    case Method::kLean: {
        float q[4];
        trilinear(c.lean.textures[0].levels, s, t, p);
        trilinear(c.lean.textures[1].levels, s, t, q);
        LeanMoments moments;
        moments.mean = {p[0], p[1]};
        moments.second = {p[2], p[3], q[0]};
        return radiance(m, glm::dot(leanMeanNormal(moments), l), leanNdf(moments, m.exponent, h),
                        l);
    }
    case Method::kVmf1:
    case Method::kVmf4: {
        // A mixture is not linear in its parameters, but the NDF of a footprint is the
        // weighted sum of its texels' NDFs: shade every texel the filter reads and blend.
        const NormalMipChain& chain = method == Method::kVmf1 ? c.vmf1 : c.vmf4;
        double diffuse = 0, ndf = 0;
        anisotropicTaps(
            chain.textures[0].levels, s, t, fp.major, fp.probes, fp.lod, repeatV,
            [&](int level, int x, int y, float w) {
                VmfLobe lobes[4];
                for (size_t j = 0; j < chain.textures.size(); ++j) {
                    const float* q = chain.textures[j].levels[size_t(level)].pixel(x, y);
                    const dvec3 rmu = decodeVector(q);
                    const double r = std::min(1.0, glm::length(rmu));
                    lobes[j].weight = q[3];
                    lobes[j].meanLength = float(r);
                    lobes[j].meanDirection = r > 1e-9 ? glm::vec3(rmu / r) : glm::vec3(0, 0, 1);
                    diffuse += w * q[3] * glm::dot(rmu, l);
                }
                ndf += w * vmfMixtureNdf(std::span(lobes, chain.textures.size()), m.exponent, h);
            });
        return radiance(m, diffuse, ndf, l);
    }
    case Method::kTextureSpace: break;
    }
    return 0;
}

Footprint footprint(const Scene& scene, double px, double py, int texW, int texH) {
    Footprint f;
    const Hit c = scene.cast(px, py);
    const Hit corners[4] = {scene.cast(px - 0.5, py - 0.5), scene.cast(px + 0.5, py - 0.5),
                            scene.cast(px - 0.5, py + 0.5), scene.cast(px + 0.5, py + 0.5)};
    f.interior = c.ok && corners[0].ok && corners[1].ok && corners[2].ok && corners[3].ok;
    if (!c.ok) return f;
    auto delta = [&](const Hit& a, const Hit& b) {
        double ds = b.s - a.s, dt = b.t - a.t;
        ds -= std::round(ds); // u wraps
        return glm::dvec2(ds * texW, dt * texH);
    };
    glm::dvec2 dx, dy;
    const Hit rx = scene.cast(px + 0.5, py), lx = scene.cast(px - 0.5, py);
    const Hit dyp = scene.cast(px, py + 0.5), dym = scene.cast(px, py - 0.5);
    dx = rx.ok && lx.ok ? delta(lx, rx)
         : rx.ok        ? 2.0 * delta(c, rx)
         : lx.ok        ? 2.0 * delta(lx, c)
                        : glm::dvec2(1, 0);
    dy = dyp.ok && dym.ok ? delta(dym, dyp)
         : dyp.ok         ? 2.0 * delta(c, dyp)
         : dym.ok         ? 2.0 * delta(dym, c)
                          : glm::dvec2(0, 1);
    const double lengthX = glm::length(dx), lengthY = glm::length(dy);
    const double longer = std::max({lengthX, lengthY, 1e-9});
    const double shorter = std::max(std::min(lengthX, lengthY), 1e-9);
    f.probes = std::clamp(int(std::ceil(longer / shorter)), 1, kMaxProbes);
    f.lod = std::log2(std::max(shorter, longer / f.probes));
    const glm::dvec2 axis = lengthX >= lengthY ? dx : dy;
    f.major = {axis.x / texW, axis.y / texH};
    f.texels = std::abs(dx.x * dy.y - dx.y * dy.x);
    return f;
}

uint32_t hash3(uint32_t a, uint32_t b, uint32_t c) {
    uint32_t h =
        a * 0x9E3779B1u ^ (b + 0x7F4A7C15u) * 0x85EBCA77u ^ (c + 0x165667B1u) * 0xC2B2AE3Du;
    h ^= h >> 15, h *= 0x2C1B3C6Du, h ^= h >> 12, h *= 0x297A2D39u, h ^= h >> 15;
    return h;
}

} // namespace

std::vector<Footprint> footprints(const Scene& scene, int texW, int texH) {
    std::vector<Footprint> result(size_t(scene.width) * size_t(scene.height));
    parallelFor(size_t(scene.height), 4, [&](size_t begin, size_t end) {
        for (size_t y = begin; y < end; ++y)
            for (int x = 0; x < scene.width; ++x)
                result[y * size_t(scene.width) + size_t(x)] =
                    footprint(scene, x + 0.5, double(y) + 0.5, texW, texH);
    });
    return result;
}

Image renderTruth(const Scene& scene, const Chains& c, const Material& m,
                  const std::vector<Footprint>& fp, const TruthSampling& sampling) {
    Image image(scene.width, scene.height, 1);
    parallelFor(size_t(scene.height), 1, [&](size_t begin, size_t end) {
        for (size_t y = begin; y < end; ++y)
            for (int x = 0; x < scene.width; ++x) {
                const Footprint& f = fp[y * size_t(scene.width) + size_t(x)];
                const int n = std::clamp(int(std::ceil(2 * std::sqrt(std::max(f.texels, 0.0)))),
                                         sampling.minPerAxis, sampling.maxPerAxis);
                double sum = 0;
                for (int j = 0; j < n; ++j)
                    for (int i = 0; i < n; ++i) {
                        const uint32_t hsh = hash3(uint32_t(x), uint32_t(y), uint32_t(j * n + i));
                        const double jx = (i + (hsh & 0xFFFF) / 65536.0) / n;
                        const double jy = (j + (hsh >> 16) / 65536.0) / n;
                        const Hit hit = scene.cast(x + jx, double(y) + jy);
                        if (!hit.ok) continue;
                        const double s = hit.s - std::floor(hit.s);
                        const double t = scene.repeatV ? hit.t - std::floor(hit.t) : hit.t;
                        float p[3];
                        bilinear(c.levelZero, s, t, scene.repeatV, p);
                        const dvec3 normal = glm::normalize(dvec3(p[0], p[1], p[2]));
                        const dvec3 l = toTangent(hit, scene.light), v = toTangent(hit, hit.view);
                        sum += shadeNormal(m, normal, l, glm::normalize(l + v));
                    }
                image.at(x, int(y), 0) = float(sum / (n * n));
            }
    });
    return image;
}

Image renderFiltered(Method method, const Scene& scene, const Chains& c, const Material& m,
                     const std::vector<Footprint>& fp) {
    Image image(scene.width, scene.height, 1);
    parallelFor(size_t(scene.height), 4, [&](size_t begin, size_t end) {
        for (size_t y = begin; y < end; ++y)
            for (int x = 0; x < scene.width; ++x) {
                const Hit hit = scene.cast(x + 0.5, double(y) + 0.5);
                if (!hit.ok) continue;
                image.at(x, int(y), 0) =
                    float(shadeFiltered(method, c, m, hit, scene.light,
                                        fp[y * size_t(scene.width) + size_t(x)], scene.repeatV));
            }
    });
    return image;
}

// Texture-space lighting: light every texel of the atlas (the normal map tiled textureSpan
// times), mip-map the lit texture, then draw by sampling it. The lighting pass costs the same
// whatever the object's size on screen.
Image renderTextureSpace(const Scene& scene, const Chains& c, const Material& m,
                         const std::vector<Footprint>& fp) {
    const int tiles = int(scene.textureSpan);
    const int w = c.normals.width * tiles, h = c.normals.height * tiles;
    Image lit(w, h, 1);
    parallelFor(size_t(h), 8, [&](size_t begin, size_t end) {
        for (size_t y = begin; y < end; ++y)
            for (int x = 0; x < w; ++x) {
                const Hit hit = scene.surfaceAt((x + 0.5) / c.normals.width,
                                                (double(y) + 0.5) / c.normals.height);
                const glm::vec3 n =
                    c.normals.normals[(y % size_t(c.normals.height)) * size_t(c.normals.width) +
                                      size_t(x % c.normals.width)];
                const dvec3 l = toTangent(hit, scene.light), v = toTangent(hit, hit.view);
                lit.at(x, int(y), 0) = float(shadeNormal(m, dvec3(n), l, glm::normalize(l + v)));
            }
    });
    std::vector<Image> levels{std::move(lit)};
    while (levels.back().width() > 1 || levels.back().height() > 1)
        levels.push_back(downsampleToNextLevel(levels.back()));
    Image image(scene.width, scene.height, 1);
    parallelFor(size_t(scene.height), 4, [&](size_t begin, size_t end) {
        for (size_t y = begin; y < end; ++y)
            for (int x = 0; x < scene.width; ++x) {
                const Hit hit = scene.cast(x + 0.5, double(y) + 0.5);
                if (!hit.ok) continue;
                // Atlas coordinates: the plane's atlas starts at x = −1.5 (s = −3 tiles).
                double s = hit.s, t = hit.t;
                if (tiles > 1) s = (s + tiles / 2.0) / tiles, t = t / tiles;
                if (s < 0 || s >= 1 || t < 0 || t >= 1) continue; // outside the atlas
                const Footprint& f = fp[y * size_t(scene.width) + size_t(x)];
                float value;
                anisotropic(levels, s, t, f.major / double(std::max(1, tiles)), f.probes, f.lod,
                            false, &value);
                image.at(x, int(y), 0) = value;
            }
    });
    return image;
}

Image renderCpu(Method method, const Scene& scene, const Chains& c, const Material& m,
                const std::vector<Footprint>& fp) {
    return method == Method::kTextureSpace ? renderTextureSpace(scene, c, m, fp)
                                           : renderFiltered(method, scene, c, m, fp);
}

// ---------------------------------------------------------------------------------------------

double rmse(const Image& a, const Image& truth, const std::vector<Footprint>& fp, double lo,
            double hi, const Scene& scene, size_t& count) {
    double sum = 0;
    count = 0;
    for (int y = 0; y < truth.height(); ++y)
        for (int x = 0; x < truth.width(); ++x) {
            const Footprint& f = fp[size_t(y) * size_t(truth.width()) + size_t(x)];
            if (!f.interior || f.texels < lo || f.texels >= hi) continue;
            // The plane's metrics stay inside the texture-space atlas (x ∈ [−1.5, 1.5], y < 3).
            if (scene.name == "plane") {
                const Hit hit = scene.cast(x + 0.5, y + 0.5);
                if (std::abs(hit.position.x) > 1.45 || hit.position.y > 2.95) continue;
            }
            const double d = double(a.at(x, y, 0)) - truth.at(x, y, 0);
            sum += d * d, ++count;
        }
    return count ? std::sqrt(sum / double(count)) : 0;
}

} // namespace meso::reference
