#include <meso/render/vmf_lobe_pairs.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace meso::render {

namespace {

// atan2 of the cross and dot products: acos of a float dot product cannot resolve below 3e-4.
float angleBetween(glm::vec3 a, glm::vec3 b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

VmfLobe lobe(float weight, glm::vec3 direction, float meanLength) {
    return {weight, glm::normalize(direction), meanLength};
}

glm::vec3 moment(const std::vector<VmfLobe>& lobes) {
    glm::vec3 sum(0);
    for (const VmfLobe& l : lobes) sum += l.weight * l.meanLength * l.meanDirection;
    return sum;
}

DecodedNormals randomBumps(int size, uint32_t seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> slope(0.0f, 0.4f);
    DecodedNormals d;
    d.width = d.height = size;
    for (int i = 0; i < size * size; ++i)
        d.normals.push_back(glm::normalize(glm::vec3(slope(rng), slope(rng), 1.0f)));
    return d;
}

NormalMipChain fourLobeChain(const DecodedNormals& normals) {
    NormalMipOptions options;
    options.method = MipMethod::kVmf;
    options.lobes = 4;
    return buildNormalMips(normals, options);
}

// Calls visit(level, x, y) for every texel of the packed levels from `firstLevel` on.
template <typename Visit>
void forEachTexel(const std::vector<VmfLobePairLevel>& packed, size_t firstLevel, Visit visit) {
    for (size_t l = firstLevel; l < packed.size(); ++l)
        for (int y = 0; y < packed[l].height; ++y)
            for (int x = 0; x < packed[l].width; ++x) visit(l, x, y);
}

} // namespace

TEST(VmfLobeCompaction, MergesNearParallelLobesByTheirMoments) {
    const float degree = 0.0174533f;
    const std::vector<VmfLobe> lobes = {lobe(0.2f, {0, 0, 1}, 0.999f),
                                        lobe(0.3f, {std::sin(degree), 0, std::cos(degree)}, 0.998f),
                                        lobe(0.4f, {0.5f, 0, 1}, 0.99f), lobe(0, {0, 0, 1}, 1)};
    const std::vector<VmfLobe> out = compactVmfLobes(lobes, 2 * degree);
    ASSERT_EQ(out.size(), 4u);
    // 1° apart: one lobe of weight 0.5 whose moment is the sum; 27° away: kept.
    EXPECT_FLOAT_EQ(out[0].weight, 0.5f);
    EXPECT_FLOAT_EQ(out[1].weight, 0.4f);
    EXPECT_EQ(out[2].weight, 0.0f);
    EXPECT_EQ(out[3].weight, 0.0f);
    const glm::vec3 merged = moment({lobes[0], lobes[1]});
    EXPECT_NEAR(glm::length(out[0].weight * out[0].meanLength * out[0].meanDirection - merged), 0,
                1e-6f);
    // The merged lobe is wider than its parts' mean width: it also holds their spread of 1°.
    EXPECT_LT(out[0].meanLength, (0.2f * 0.999f + 0.3f * 0.998f) / 0.5f - 1e-5f);
    EXPECT_NEAR(glm::length(moment(out) - moment(lobes)), 0, 1e-6f);
}

TEST(VmfLobeCompaction, KeepsLobesFartherApartSortedByWeight) {
    const std::vector<VmfLobe> lobes = {lobe(0.1f, {1, 0, 1}, 1), lobe(0.6f, {0, 0, 1}, 0.9f),
                                        lobe(0.3f, {-1, 0, 1}, 0.95f), lobe(0, {0, 1, 0}, 1)};
    const std::vector<VmfLobe> out = compactVmfLobes(lobes, 0.0349f);
    EXPECT_FLOAT_EQ(out[0].weight, 0.6f);
    EXPECT_FLOAT_EQ(out[1].weight, 0.3f);
    EXPECT_FLOAT_EQ(out[2].weight, 0.1f);
    EXPECT_EQ(out[3].weight, 0.0f);
    EXPECT_FLOAT_EQ(out[1].meanLength, 0.95f);
}

TEST(VmfLobePairs, DecodeAsTheChainStoresThem) {
    const NormalMipChain chain = fourLobeChain(randomBumps(16, 5));
    const std::vector<VmfLobePairLevel> packed = packVmfLobePairs(chain, 0.0f);
    ASSERT_EQ(packed.size(), chain.textures[0].levels.size());
    for (size_t l = 0; l < packed.size(); ++l)
        EXPECT_EQ(packed[l].width, chain.textures[0].levels[l].width());
    forEachTexel(packed, 0, [&](size_t l, int x, int y) {
        const std::vector<VmfLobe> want = compactVmfLobes(vmfLobesAt(chain, int(l), x, y), 0.0f);
        const std::vector<VmfLobe> got = unpackVmfLobePair(packed[l], x, y);
        for (size_t j = 0; j < 4; ++j) {
            // Half floats: weights to 2^-11 relative, 1 - r to 2^-11 relative (so a single
            // normal's r = 1 stays exactly 1); 16-bit octahedral directions.
            EXPECT_NEAR(got[j].weight, want[j].weight, 1e-3f * want[j].weight);
            if (want[j].weight == 0) continue;
            EXPECT_NEAR(1 - got[j].meanLength, 1 - want[j].meanLength,
                        1e-3f * (1 - want[j].meanLength) + 1e-7f);
            EXPECT_LT(angleBetween(got[j].meanDirection, want[j].meanDirection), 1e-4f);
        }
    });
    // Level 0 holds one normal per texel: one lobe, r = 1 exactly.
    const std::vector<VmfLobe> top = unpackVmfLobePair(packed[0], 3, 4);
    EXPECT_EQ(top[0].weight, 1.0f);
    EXPECT_EQ(top[0].meanLength, 1.0f);
    EXPECT_EQ(top[1].weight, 0.0f);
}

TEST(VmfLobePairs, MergingKeepsEveryTexelsMeanNormal) {
    const NormalMipChain chain = fourLobeChain(randomBumps(16, 7));
    const std::vector<VmfLobePairLevel> packed = packVmfLobePairs(chain, 0.2f);
    const auto count = [](const std::vector<VmfLobe>& lobes) {
        return std::count_if(lobes.begin(), lobes.end(),
                             [](const VmfLobe& v) { return v.weight > 0; });
    };
    int merged = 0;
    forEachTexel(packed, 1, [&](size_t l, int x, int y) {
        const std::vector<VmfLobe> want = vmfLobesAt(chain, int(l), x, y);
        const std::vector<VmfLobe> got = unpackVmfLobePair(packed[l], x, y);
        EXPECT_LT(glm::length(moment(got) - moment(want)), 2e-3f);
        merged += int(count(want) - count(got));
    });
    EXPECT_GT(merged, 0); // 11° merges some of the random bumps' lobes
}

} // namespace meso::render
