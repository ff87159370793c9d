// Normal-map mip chains: box, Toksvig 2005, LEAN (Olano & Baker 2010), vMF lobes (Han et al.
// 2007). See normal_mips.h for the layouts and filtered_lobes.h for how they are shaded.
#include <meso/filter/normal_mips.h>

#include <meso/core/check.h>
#include <meso/core/normal_codes.h>
#include <meso/core/parallel.h>
#include <meso/core/progress.h>
#include <meso/filter/filtered_lobes.h>
#include <meso/filter/mip_pyramid.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace meso {

namespace {

// The linear statistics every level keeps: N̄ (3), E[b] (2), E[bx²], E[by²], E[bx by].
constexpr int kStats = 8;

struct StatsLevel {
    int width = 0;
    int height = 0;
    std::vector<float> values; // width × height × kStats
    const float* at(int x, int y) const {
        return values.data() + (size_t(y) * size_t(width) + size_t(x)) * kStats;
    }
};

StatsLevel levelZeroStats(const DecodedNormals& normals) {
    StatsLevel level{normals.width, normals.height, {}};
    level.values.resize(normals.normals.size() * kStats);
    parallelFor(normals.normals.size(), 4096, [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            const glm::vec3 n = normals.normals[i];
            const LeanMoments m = leanMomentsOfNormal(glm::dvec3(n));
            float* s = level.values.data() + i * kStats;
            s[0] = n.x, s[1] = n.y, s[2] = n.z;
            s[3] = float(m.mean.x), s[4] = float(m.mean.y);
            s[5] = float(m.second.x), s[6] = float(m.second.y), s[7] = float(m.second.z);
        }
    });
    return level;
}

float encodeUnit(float v) { return 0.5f + 0.5f * v; }

// Per-axis slope variance σ² of a texel's normals from its statistics (see NormalMipChain).
double slopeVariance(MipMethod method, const float* s) {
    if (method == MipMethod::kLean) {
        const double vx = std::max(0.0, double(s[5]) - double(s[3]) * s[3]);
        const double vy = std::max(0.0, double(s[6]) - double(s[4]) * s[4]);
        return 0.5 * (vx + vy);
    }
    const double r = std::clamp(double(glm::length(glm::vec3(s[0], s[1], s[2]))), 1e-6, 1.0);
    return (1.0 - r) / r;
}

float perceptualRoughness(double baseRoughness, double variance) {
    const double alpha0 = baseRoughness * baseRoughness;
    const double alpha = std::sqrt(alpha0 * alpha0 + 2.0 * variance);
    return float(std::clamp(std::sqrt(alpha), 0.0, 1.0));
}

// A deterministic hash to jitter the samples EM draws from large footprints.
uint32_t hash(uint32_t a, uint32_t b, uint32_t c) {
    uint32_t h =
        a * 0x9E3779B1u ^ (b + 0x7F4A7C15u) * 0x85EBCA77u ^ (c + 0x165667B1u) * 0xC2B2AE3Du;
    h ^= h >> 15, h *= 0x2C1B3C6Du, h ^= h >> 12, h *= 0x297A2D39u, h ^= h >> 15;
    return h;
}

// The level-0 normals under a texel of level `level`, with their area weights; at most about
// maxSamples of them: larger footprints are cut into strata, one jittered sample each, weighted
// by the stratum's total weight.
void footprintSamples(const DecodedNormals& normals, const std::vector<AxisTap>& tapsX,
                      const std::vector<AxisTap>& tapsY, int maxSamples, uint32_t seed,
                      std::vector<glm::vec3>& samples, std::vector<float>& weights) {
    samples.clear(), weights.clear();
    const int side = std::max(1, int(std::sqrt(double(maxSamples))));
    const int nx = int(tapsX.size()), ny = int(tapsY.size());
    const int strideX = (nx + side - 1) / side, strideY = (ny + side - 1) / side;
    for (int sy = 0; sy < ny; sy += strideY)
        for (int sx = 0; sx < nx; sx += strideX) {
            const int ex = std::min(nx, sx + strideX), ey = std::min(ny, sy + strideY);
            float weight = 0;
            for (int y = sy; y < ey; ++y)
                for (int x = sx; x < ex; ++x)
                    weight += tapsY[size_t(y)].weight * tapsX[size_t(x)].weight;
            int px = sx, py = sy;
            if (strideX > 1 || strideY > 1) {
                const uint32_t h = hash(seed, uint32_t(sx), uint32_t(sy));
                px = sx + int(h % uint32_t(ex - sx));
                py = sy + int((h >> 16) % uint32_t(ey - sy));
            }
            const size_t index = size_t(tapsY[size_t(py)].source) * size_t(normals.width) +
                                 size_t(tapsX[size_t(px)].source);
            samples.push_back(normals.normals[index]);
            weights.push_back(weight);
        }
}

void writeLobes(std::vector<MipTexture>& textures, int level, int x, int y,
                const std::vector<VmfLobe>& lobes) {
    for (size_t j = 0; j < lobes.size(); ++j) {
        float* p = textures[j].levels[size_t(level)].pixel(x, y);
        const glm::vec3 v = lobes[j].meanDirection * lobes[j].meanLength;
        p[0] = encodeUnit(v.x), p[1] = encodeUnit(v.y), p[2] = encodeUnit(v.z);
        p[3] = lobes[j].weight;
    }
}

} // namespace

const char* toString(MipMethod method) {
    switch (method) {
    case MipMethod::kBox: return "box";
    case MipMethod::kToksvig: return "toksvig";
    case MipMethod::kLean: return "lean";
    case MipMethod::kVmf: return "vmf";
    }
    return "box";
}

std::optional<MipMethod> parseMipMethod(const std::string& name) {
    for (MipMethod m : {MipMethod::kBox, MipMethod::kToksvig, MipMethod::kLean, MipMethod::kVmf})
        if (name == toString(m)) return m;
    return std::nullopt;
}

Result<DecodedNormals> decodeNormalMap(const Image& map, const std::string& path) {
    if (map.channels() < 2)
        return inputError(path, "has " + std::to_string(map.channels()) +
                                    " channel; a normal map needs at least two (x, y[, z])");
    DecodedNormals decoded;
    decoded.width = map.width(), decoded.height = map.height();
    decoded.normals.resize(map.pixelCount());
    const int channels = map.channels();
    for (size_t i = 0; i < map.pixelCount(); ++i) {
        const float* p = map.data() + i * size_t(channels);
        glm::vec3 n = rgbCodeVector(p, channels);
        const float length = glm::length(n);
        if (std::abs(length - 1.0) > kUnitTolerance) ++decoded.offSphere;
        if (length < 1e-6f) {
            ++decoded.zeroLength;
            n = {0, 0, 1};
        } else {
            n /= length;
        }
        decoded.normals[i] = n;
    }
    return decoded;
}

NormalMipChain buildNormalMips(const DecodedNormals& normals, const NormalMipOptions& options) {
    MESO_CHECK(normals.width > 0 && normals.height > 0 &&
                   normals.normals.size() == size_t(normals.width) * size_t(normals.height),
               "normals must hold width * height entries");
    MESO_CHECK(options.lobes >= 1 && options.lobes <= 4, "lobes must be in 1..4");
    MESO_CHECK(options.method == MipMethod::kVmf || options.lobes == 1,
               "only vmf takes more than one lobe");
    const int levelCount = mipLevelCount(normals.width, normals.height);
    uint64_t totalTexels = 0;
    for (int l = 0; l < levelCount; ++l) {
        const LevelSize s = mipLevelSize(normals.width, normals.height, l);
        totalTexels += uint64_t(s.width) * uint64_t(s.height);
    }
    Progress progress(std::string("mips (") + toString(options.method) + ")", totalTexels,
                      "texels");

    NormalMipChain chain;
    chain.method = options.method;
    chain.lobes = options.lobes;
    switch (options.method) {
    case MipMethod::kBox:
        chain.textures = {
            {"", "RGB = 0.5 + 0.5 n (unit normal, box-filtered and renormalized)", false, {}}};
        break;
    case MipMethod::kToksvig:
        chain.textures = {
            {"", "RGB = 0.5 + 0.5 N (unnormalized average normal; Toksvig length |N|)", false, {}}};
        break;
    case MipMethod::kLean:
        chain.textures = {
            {"", "RGBA = E[bx], E[by], E[bx^2], E[by^2]; b = (n.x, n.y) / n.z (LEAN)", true, {}},
            {"_moments_xy", "R = E[bx by]; b = (n.x, n.y) / n.z (LEAN)", true, {}}};
        break;
    case MipMethod::kVmf:
        for (int j = 0; j < options.lobes; ++j)
            chain.textures.push_back({j == 0 ? "" : "_lobe" + std::to_string(j),
                                      "vMF lobe " + std::to_string(j + 1) + " of " +
                                          std::to_string(options.lobes) +
                                          ": RGB = 0.5 + 0.5 r mu (mean length r, direction mu), "
                                          "A = mixture weight",
                                      false,
                                      {}});
        break;
    }

    const bool mixture = options.method == MipMethod::kVmf && options.lobes > 1;
    StatsLevel stats = levelZeroStats(normals);
    for (int level = 0; level < levelCount; ++level) {
        if (level > 0) {
            const LevelSize next = mipLevelSize(normals.width, normals.height, level);
            stats.values = downsampleArea(stats.values, stats.width, stats.height, kStats,
                                          next.width, next.height);
            stats.width = next.width, stats.height = next.height;
        }
        const int w = stats.width, h = stats.height;
        const int channelsPerTexture[] = {options.method == MipMethod::kLean  ? 4
                                          : options.method == MipMethod::kVmf ? 4
                                                                              : 3,
                                          options.method == MipMethod::kLean ? 1 : 4};
        for (size_t t = 0; t < chain.textures.size(); ++t)
            chain.textures[t].levels.emplace_back(w, h, channelsPerTexture[t == 0 ? 0 : 1]);
        chain.roughness.emplace_back(w, h, 1);
        const auto tapsX =
            mixture ? areaTaps(normals.width, w) : std::vector<std::vector<AxisTap>>{};
        const auto tapsY =
            mixture ? areaTaps(normals.height, h) : std::vector<std::vector<AxisTap>>{};

        const size_t grain = std::max<size_t>(1, mixture ? 1 : size_t(16384 / std::max(1, w)));
        parallelFor(size_t(h), grain, [&](size_t begin, size_t end) {
            std::vector<glm::vec3> samples;
            std::vector<float> weights;
            for (size_t yy = begin; yy < end; ++yy) {
                const int y = int(yy);
                for (int x = 0; x < w; ++x) {
                    const float* s = stats.at(x, y);
                    const glm::vec3 mean(s[0], s[1], s[2]);
                    const float length = glm::length(mean);
                    chain.roughness[size_t(level)].at(x, y, 0) = perceptualRoughness(
                        options.baseRoughness, slopeVariance(options.method, s));
                    switch (options.method) {
                    case MipMethod::kBox: {
                        const glm::vec3 n = length > 1e-9f ? mean / length : glm::vec3(0, 0, 1);
                        float* p = chain.textures[0].levels[size_t(level)].pixel(x, y);
                        p[0] = encodeUnit(n.x), p[1] = encodeUnit(n.y), p[2] = encodeUnit(n.z);
                        break;
                    }
                    case MipMethod::kToksvig: {
                        float* p = chain.textures[0].levels[size_t(level)].pixel(x, y);
                        p[0] = encodeUnit(mean.x), p[1] = encodeUnit(mean.y),
                        p[2] = encodeUnit(mean.z);
                        break;
                    }
                    case MipMethod::kLean: {
                        float* p = chain.textures[0].levels[size_t(level)].pixel(x, y);
                        p[0] = s[3], p[1] = s[4], p[2] = s[5], p[3] = s[6];
                        chain.textures[1].levels[size_t(level)].at(x, y, 0) = s[7];
                        break;
                    }
                    case MipMethod::kVmf: {
                        std::vector<VmfLobe> lobes(static_cast<size_t>(options.lobes));
                        if (!mixture || level == 0) {
                            // One lobe: the ML fit is the mean vector itself (linear in the
                            // normals); at level 0 each texel holds one normal.
                            lobes[0].weight = 1;
                            lobes[0].meanDirection =
                                length > 1e-9f ? mean / length : glm::vec3(0, 0, 1);
                            lobes[0].meanLength = std::min(1.0f, length);
                            for (size_t j = 1; j < lobes.size(); ++j) {
                                lobes[j] = lobes[0];
                                lobes[j].weight = 0;
                            }
                        } else {
                            footprintSamples(
                                normals, tapsX[size_t(x)], tapsY[size_t(y)], options.maxFitSamples,
                                hash(uint32_t(level), uint32_t(x), uint32_t(y)), samples, weights);
                            lobes = fitVmfMixture(samples, weights, options.lobes,
                                                  options.emIterations);
                        }
                        writeLobes(chain.textures, level, x, y, lobes);
                        break;
                    }
                    }
                }
                progress.advance(uint64_t(w));
            }
        });
    }
    progress.finish();
    return chain;
}

std::vector<VmfLobe> vmfLobesAt(const NormalMipChain& chain, int level, int x, int y) {
    MESO_CHECK(chain.method == MipMethod::kVmf, "chain must be a vmf chain");
    std::vector<VmfLobe> lobes;
    for (const MipTexture& texture : chain.textures) {
        const float* p = texture.levels[size_t(level)].pixel(x, y);
        const glm::vec3 v(2 * p[0] - 1, 2 * p[1] - 1, 2 * p[2] - 1);
        VmfLobe lobe;
        lobe.weight = p[3];
        lobe.meanLength = std::min(1.0f, glm::length(v));
        lobe.meanDirection = lobe.meanLength > 1e-9f ? v / lobe.meanLength : glm::vec3(0, 0, 1);
        lobes.push_back(lobe);
    }
    return lobes;
}

} // namespace meso
