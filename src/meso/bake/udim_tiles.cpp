#include <meso/bake/udim_tiles.h>

#include <cmath>

namespace meso {

int udimTileOf(glm::vec2 a, glm::vec2 b, glm::vec2 c) {
    const glm::vec2 centroid = (a + b + c) / 3.0f;
    if (!(centroid.x >= 0 && centroid.x < 10 && centroid.y >= 0 && centroid.y < 100)) return -1;
    return 1001 + int(std::floor(centroid.x)) + 10 * int(std::floor(centroid.y));
}

UdimTiles findUdimTiles(const Mesh& low, int uvSet) {
    UdimTiles found;
    std::vector<bool> used(1000, false);
    const std::vector<glm::vec2>& uv = low.uvSets[size_t(uvSet)];
    for (size_t c = 0; c + 2 < low.indices.size(); c += 3) {
        const int tile =
            udimTileOf(uv[low.indices[c]], uv[low.indices[c + 1]], uv[low.indices[c + 2]]);
        if (tile < 0)
            ++found.outsideTriangles;
        else
            used[size_t(tile - 1001)] = true;
    }
    for (int t = 0; t < 1000; ++t)
        if (used[size_t(t)]) found.tiles.push_back(1001 + t);
    return found;
}

std::vector<glm::vec2> bakeCornerUvs(const Mesh& low, int uvSet, int udimTile,
                                     const std::vector<uint8_t>& lowTriangles) {
    std::vector<glm::vec2> uvs(low.indices.size());
    for (size_t c = 0; c < uvs.size(); ++c) uvs[c] = low.uvSets[size_t(uvSet)][low.indices[c]];
    if (!lowTriangles.empty())
        for (size_t c = 0; c < uvs.size(); c += 3)
            if (!lowTriangles[c / 3]) uvs[c] = uvs[c + 1] = uvs[c + 2] = glm::vec2(-1.0f);
    if (udimTile < 0) return uvs;
    const glm::vec2 origin = udimTileOrigin(udimTile);
    for (size_t c = 0; c < uvs.size(); c += 3) {
        const bool inside = udimTileOf(uvs[c], uvs[c + 1], uvs[c + 2]) == udimTile;
        for (size_t k = c; k < c + 3; ++k) uvs[k] = inside ? uvs[k] - origin : glm::vec2(-1.0f);
    }
    return uvs;
}

} // namespace meso
