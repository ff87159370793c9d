#include <meso/render/vmf_lobe_pairs.h>

#include <meso/core/check.h>
#include <meso/core/parallel.h>
#include <meso/maps/octahedral.h>

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cmath>

namespace meso::render {

namespace {

void packLobe(const VmfLobe& lobe, uint32_t* out) {
    const glm::vec2 square = octProject(lobe.meanDirection);
    out[0] = glm::packUnorm2x16(square * 0.5f + 0.5f);
    out[1] = glm::packHalf2x16(glm::vec2(1.0f - lobe.meanLength, lobe.weight));
}

VmfLobe unpackLobe(const uint32_t* in) {
    VmfLobe lobe;
    lobe.meanDirection = octUnproject(glm::unpackUnorm2x16(in[0]) * 2.0f - 1.0f);
    const glm::vec2 spreadWeight = glm::unpackHalf2x16(in[1]);
    lobe.meanLength = 1.0f - spreadWeight.x;
    lobe.weight = spreadWeight.y;
    return lobe;
}

} // namespace

std::vector<VmfLobe> compactVmfLobes(std::vector<VmfLobe> lobes, float mergeAngle) {
    const auto heavier = [](const VmfLobe& a, const VmfLobe& b) { return a.weight > b.weight; };
    std::stable_sort(lobes.begin(), lobes.end(), heavier);
    const float cosine = std::cos(mergeAngle);
    std::vector<VmfLobe> kept;
    for (const VmfLobe& lobe : lobes) {
        if (lobe.weight <= 0) continue;
        auto near = std::find_if(kept.begin(), kept.end(), [&](const VmfLobe& k) {
            return glm::dot(k.meanDirection, lobe.meanDirection) >= cosine;
        });
        if (near == kept.end()) {
            kept.push_back(lobe);
            continue;
        }
        // Moments add: the merged lobe's α r μ is the sum of both, its weight the sum of weights.
        const glm::vec3 moment = near->weight * near->meanLength * near->meanDirection +
                                 lobe.weight * lobe.meanLength * lobe.meanDirection;
        const float weight = near->weight + lobe.weight, length = glm::length(moment);
        near->weight = weight;
        near->meanLength = std::min(1.0f, length / weight);
        if (length > 0) near->meanDirection = moment / length;
    }
    std::stable_sort(kept.begin(), kept.end(), heavier);
    const VmfLobe empty{0, kept.empty() ? glm::vec3(0, 0, 1) : kept[0].meanDirection, 1};
    kept.resize(lobes.size(), empty);
    return kept;
}

std::vector<VmfLobePairLevel> packVmfLobePairs(const NormalMipChain& chain, float mergeAngle) {
    MESO_CHECK(chain.method == MipMethod::kVmf && !chain.textures.empty() &&
                   chain.textures.size() <= 4,
               "packVmfLobePairs needs a vmf chain of 1 to 4 lobes");
    std::vector<VmfLobePairLevel> levels(chain.textures[0].levels.size());
    for (size_t l = 0; l < levels.size(); ++l) {
        VmfLobePairLevel& level = levels[l];
        level.width = chain.textures[0].levels[l].width();
        level.height = chain.textures[0].levels[l].height();
        const size_t texels = size_t(level.width) * size_t(level.height);
        for (auto& t : level.texels) t.assign(texels * 4, 0);
        parallelFor(size_t(level.height), 16, [&](size_t y0, size_t y1) {
            for (size_t y = y0; y < y1; ++y)
                for (int x = 0; x < level.width; ++x) {
                    std::vector<VmfLobe> lobes =
                        compactVmfLobes(vmfLobesAt(chain, int(l), x, int(y)), mergeAngle);
                    lobes.resize(4, VmfLobe{0, lobes[0].meanDirection, 1});
                    const size_t at = (y * size_t(level.width) + size_t(x)) * 4;
                    for (int j = 0; j < 4; ++j)
                        packLobe(lobes[size_t(j)],
                                 &level.texels[size_t(j / 2)][at + size_t(j % 2) * 2]);
                }
        });
    }
    return levels;
}

std::vector<VmfLobe> unpackVmfLobePair(const VmfLobePairLevel& level, int x, int y) {
    const size_t at = (size_t(y) * size_t(level.width) + size_t(x)) * 4;
    std::vector<VmfLobe> lobes;
    for (int j = 0; j < 4; ++j)
        lobes.push_back(unpackLobe(&level.texels[size_t(j / 2)][at + size_t(j % 2) * 2]));
    return lobes;
}

} // namespace meso::render
