#include <meso/filter/normal_mips.h>

#include <meso/core/parallel.h>
#include <meso/filter/filtered_lobes.h>
#include <meso/filter/mip_pyramid.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

namespace meso {

namespace {

// A V-groove: columns alternate between normals tilted by ±angle about y, so each 2 × 2 block
// averages to the flat normal.
DecodedNormals vGroove(int size, double angle) {
    DecodedNormals d;
    d.width = d.height = size;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            d.normals.push_back(
                glm::vec3(float((x % 2 ? -1 : 1) * std::sin(angle)), 0.0f, float(std::cos(angle))));
    return d;
}

DecodedNormals randomBumps(int width, int height, uint32_t seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> slope(0.0f, 0.3f);
    DecodedNormals d;
    d.width = width, d.height = height;
    for (int i = 0; i < width * height; ++i)
        d.normals.push_back(glm::normalize(glm::vec3(slope(rng), slope(rng), 1.0f)));
    return d;
}

glm::vec3 decode(const float* p) { return {2 * p[0] - 1, 2 * p[1] - 1, 2 * p[2] - 1}; }

NormalMipChain build(const DecodedNormals& d, MipMethod method, int lobes = 1) {
    NormalMipOptions options;
    options.method = method;
    options.lobes = lobes;
    return buildNormalMips(d, options);
}

constexpr double kGrooveAngle = 0.15;

} // namespace

TEST(NormalMipsVGroove, BoxGivesTheFlatNormal) {
    const NormalMipChain chain = build(vGroove(8, kGrooveAngle), MipMethod::kBox);
    const glm::vec3 n = decode(chain.textures[0].levels[1].pixel(2, 1));
    EXPECT_NEAR(n.x, 0.0f, 1e-6f);
    EXPECT_NEAR(n.z, 1.0f, 1e-6f);
}

TEST(NormalMipsVGroove, ToksvigWidensTheLobeToTheGroovesVariance) {
    const NormalMipChain chain = build(vGroove(8, kGrooveAngle), MipMethod::kToksvig);
    const glm::vec3 average = decode(chain.textures[0].levels[1].pixel(2, 1));
    EXPECT_NEAR(glm::length(average), std::cos(kGrooveAngle), 1e-6);
    // The slopes are ±tan α in x and 0 in y: per-axis variance tan²α / 2, which Toksvig's
    // 1 / (f s) − 1 / s must match (within 5% for small α).
    const double s = 64, f = toksvigFactor(glm::length(average), s);
    const double added = 1 / (f * s) - 1 / s, truth = std::pow(std::tan(kGrooveAngle), 2) / 2;
    EXPECT_NEAR(added / truth, 1.0, 0.05);
}

TEST(NormalMipsVGroove, LeanRecoversTheAnisotropicSlopeVariance) {
    const NormalMipChain chain = build(vGroove(8, kGrooveAngle), MipMethod::kLean);
    const float* p = chain.textures[0].levels[1].pixel(2, 1);
    LeanMoments m;
    m.mean = {p[0], p[1]};
    m.second = {p[2], p[3], chain.textures[1].levels[1].at(2, 1, 0)};
    const double s = 64;
    const glm::dvec3 sigma = leanCovariance(m, s);
    EXPECT_NEAR(sigma.x - blinnPhongSlopeVariance(s), std::pow(std::tan(kGrooveAngle), 2), 1e-6);
    EXPECT_NEAR(sigma.y - blinnPhongSlopeVariance(s), 0.0, 1e-9);
    EXPECT_NEAR(sigma.z, 0.0, 1e-9);
    EXPECT_NEAR(m.mean.x, 0.0, 1e-7);
}

TEST(NormalMipsVGroove, OneVmfLobeGetsTheGroovesSpread) {
    const NormalMipChain chain = build(vGroove(8, kGrooveAngle), MipMethod::kVmf);
    const VmfLobe lobe = vmfLobesAt(chain, 1, 2, 1)[0];
    EXPECT_NEAR(lobe.meanDirection.z, 1.0f, 1e-6f);
    // A vMF's per-axis variance is about 1 / κ; the groove's is tan²α / 2.
    const double kappa = vmfConcentration(lobe.meanLength);
    EXPECT_NEAR((1 / kappa) / (std::pow(std::tan(kGrooveAngle), 2) / 2), 1.0, 0.05);
}

TEST(NormalMipsVGroove, TwoVmfLobesFindBothFacets) {
    const NormalMipChain chain = build(vGroove(8, kGrooveAngle), MipMethod::kVmf, 2);
    const auto lobes = vmfLobesAt(chain, 2, 1, 1);
    ASSERT_EQ(lobes.size(), 2u);
    EXPECT_NEAR(lobes[0].weight, 0.5f, 1e-3f);
    EXPECT_NEAR(lobes[1].weight, 0.5f, 1e-3f);
    EXPECT_NEAR(std::abs(lobes[0].meanDirection.x), std::sin(kGrooveAngle), 1e-3);
    EXPECT_NEAR(lobes[0].meanDirection.x, -lobes[1].meanDirection.x, 1e-3);
    EXPECT_GT(lobes[0].meanLength, 0.999f); // each facet is a single direction
}

TEST(NormalMipsLean, MipOfMomentsEqualsMomentsOfTheCoveredNormals) {
    const DecodedNormals d = randomBumps(32, 32, 3);
    const NormalMipChain chain = build(d, MipMethod::kLean);
    for (int level = 1; level < 6; ++level) {
        const int block = 1 << level;
        for (int y = 0; y < (32 >> level); y += 3)
            for (int x = 0; x < (32 >> level); x += 2) {
                LeanMoments sum;
                for (int j = 0; j < block; ++j)
                    for (int i = 0; i < block; ++i) {
                        const LeanMoments m = leanMomentsOfNormal(
                            glm::dvec3(d.normals[size_t((y * block + j) * 32 + x * block + i)]));
                        sum.mean += m.mean, sum.second += m.second;
                    }
                const double n = double(block * block);
                const float* p = chain.textures[0].levels[size_t(level)].pixel(x, y);
                EXPECT_NEAR(p[0], sum.mean.x / n, 1e-5);
                EXPECT_NEAR(p[1], sum.mean.y / n, 1e-5);
                EXPECT_NEAR(p[2], sum.second.x / n, 1e-5);
                EXPECT_NEAR(p[3], sum.second.y / n, 1e-5);
                EXPECT_NEAR(chain.textures[1].levels[size_t(level)].at(x, y, 0), sum.second.z / n,
                            1e-5);
            }
    }
}

TEST(NormalMipsLean, EachLevelIsTheBoxMipOfTheLevelAbove) {
    const NormalMipChain chain = build(randomBumps(16, 16, 4), MipMethod::kLean);
    for (size_t level = 1; level < chain.textures[0].levels.size(); ++level) {
        const Image mipped = downsampleToNextLevel(chain.textures[0].levels[level - 1]);
        const Image& stored = chain.textures[0].levels[level];
        for (size_t i = 0; i < stored.values().size(); ++i)
            EXPECT_NEAR(stored.values()[i], mipped.values()[i], 1e-5);
    }
}

TEST(NormalMipsVmf, TopLevelRecoversTheConcentrationOfSampledNormals) {
    // Level-0 normals drawn from vMF(κ = 40) about +Z (Wood 1994); the 1 × 1 level's lobe must
    // give κ back within 5%.
    const double kappa = 40;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> uniform(0, 1);
    DecodedNormals d;
    d.width = d.height = 128;
    for (int i = 0; i < 128 * 128; ++i) {
        const double u = uniform(rng), phi = 2 * M_PI * uniform(rng);
        const double w = 1 + std::log(u + (1 - u) * std::exp(-2 * kappa)) / kappa;
        const double r = std::sqrt(1 - w * w);
        d.normals.push_back(
            glm::vec3(float(r * std::cos(phi)), float(r * std::sin(phi)), float(w)));
    }
    const NormalMipChain chain = build(d, MipMethod::kVmf);
    const VmfLobe top = vmfLobesAt(chain, 7, 0, 0)[0];
    EXPECT_NEAR(vmfConcentration(top.meanLength) / kappa, 1.0, 0.05);
}

TEST(NormalMipsVmf, SameBytesAtAnyThreadCount) {
    const DecodedNormals d = randomBumps(48, 40, 9);
    NormalMipChain one, two;
    {
        ThreadLimit limit(1);
        one = build(d, MipMethod::kVmf, 3);
    }
    {
        ThreadLimit limit(2);
        two = build(d, MipMethod::kVmf, 3);
    }
    for (size_t t = 0; t < one.textures.size(); ++t)
        for (size_t l = 0; l < one.textures[t].levels.size(); ++l)
            EXPECT_EQ(one.textures[t].levels[l], two.textures[t].levels[l]) << t << " " << l;
}

TEST(NormalMipsVmf, MixtureWeightsSumToOne) {
    const NormalMipChain chain = build(randomBumps(16, 16, 2), MipMethod::kVmf, 4);
    for (int level = 0; level < 5; ++level) {
        const auto lobes = vmfLobesAt(chain, level, 0, 0);
        float sum = 0;
        for (const VmfLobe& l : lobes) sum += l.weight;
        EXPECT_NEAR(sum, 1.0f, 1e-5f) << level;
    }
}

TEST(NormalMips, NonPowerOfTwoChainKeepsTheMeanNormal) {
    const DecodedNormals d = randomBumps(13, 7, 6);
    const NormalMipChain chain = build(d, MipMethod::kToksvig);
    ASSERT_EQ(chain.textures[0].levels.size(), 4u);
    glm::dvec3 expected(0);
    for (const glm::vec3& n : d.normals) expected += glm::dvec3(n);
    expected /= double(d.normals.size());
    for (const Image& level : chain.textures[0].levels) {
        glm::dvec3 mean(0);
        for (int y = 0; y < level.height(); ++y)
            for (int x = 0; x < level.width(); ++x) mean += glm::dvec3(decode(level.pixel(x, y)));
        mean /= double(level.pixelCount());
        EXPECT_NEAR(glm::length(mean - expected), 0.0, 1e-5);
    }
    EXPECT_EQ(chain.textures[0].levels[3].width(), 1);
}

TEST(NormalMips, RoughnessGrowsWithTheSpreadOfNormals) {
    const NormalMipChain flat = build(vGroove(4, 0.0), MipMethod::kToksvig);
    const NormalMipChain groove = build(vGroove(4, kGrooveAngle), MipMethod::kToksvig);
    EXPECT_NEAR(flat.roughness[1].at(0, 0, 0), 0.0f, 1e-3f);
    // α = sqrt(2σ²) with σ² = (1 − cos α) / cos α; perceptual roughness = sqrt(α).
    const double sigma2 = (1 - std::cos(kGrooveAngle)) / std::cos(kGrooveAngle);
    EXPECT_NEAR(groove.roughness[1].at(0, 0, 0), std::sqrt(std::sqrt(2 * sigma2)), 1e-4);
    EXPECT_NEAR(groove.roughness[0].at(0, 0, 0), 0.0f, 1e-3f);
}

TEST(NormalMapDecode, CountsAndRenormalizesTexelsOffTheUnitSphere) {
    Image map(4, 4, 3);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const float scale = y == 0 ? 0.5f : 1.0f; // one row at half length
            map.at(x, y, 0) = 0.5f + 0.5f * 0.6f * scale;
            map.at(x, y, 1) = 0.5f;
            map.at(x, y, 2) = 0.5f + 0.5f * 0.8f * scale;
        }
    map.at(3, 3, 0) = map.at(3, 3, 1) = map.at(3, 3, 2) = 0.5f; // zero vector
    const Result<DecodedNormals> d = decodeNormalMap(map, "m.png");
    ASSERT_TRUE(d.ok());
    EXPECT_EQ(d->offSphere, 5u);
    EXPECT_EQ(d->zeroLength, 1u);
    EXPECT_DOUBLE_EQ(d->offSphereShare(), 5.0 / 16.0);
    EXPECT_NEAR(glm::length(d->normals[0]), 1.0f, 1e-6f);
    EXPECT_NEAR(d->normals[0].x, 0.6f, 1e-6f);
    EXPECT_EQ(d->normals[15], glm::vec3(0, 0, 1));
}

TEST(NormalMapDecode, TwoChannelMapsRebuildZ) {
    Image map(1, 1, 2);
    map.at(0, 0, 0) = 0.5f + 0.5f * 0.6f, map.at(0, 0, 1) = 0.5f;
    const Result<DecodedNormals> d = decodeNormalMap(map, "m.png");
    ASSERT_TRUE(d.ok());
    EXPECT_NEAR(d->normals[0].z, 0.8f, 1e-6f);
    EXPECT_EQ(d->offSphere, 0u);
}

TEST(NormalMapDecode, OneChannelImageIsAnInputError) {
    const Result<DecodedNormals> d = decodeNormalMap(Image(2, 2, 1), "height.png");
    ASSERT_FALSE(d.ok());
    EXPECT_EQ(d.error().file, "height.png");
    EXPECT_EQ(d.error().kind, ErrorKind::kInput);
    EXPECT_NE(d.error().problem.find("at least two"), std::string::npos);
}

} // namespace meso
