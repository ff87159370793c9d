#include <meso/bake/high_attributes.h>

#include <meso/mesh/curvature.h>

#include <algorithm>
#include <cmath>

namespace meso {

namespace {

glm::vec3 hsvToRgb(float h, float s, float v) {
    const float k[3] = {5.0f, 3.0f, 1.0f};
    glm::vec3 rgb;
    for (int c = 0; c < 3; ++c) {
        const float x = std::fmod(k[c] + 6.0f * h, 6.0f);
        rgb[c] = v - v * s * std::clamp(std::min(x, 4.0f - x), 0.0f, 1.0f);
    }
    return rgb;
}

// Bilinear, repeating, at a v-up UV (mesh.h) over texel centres.
glm::vec3 sampleRepeat(const Image& image, glm::vec2 uv) {
    const int w = image.width(), h = image.height(), channels = image.channels();
    const float x = uv.x * float(w) - 0.5f, y = (1.0f - uv.y) * float(h) - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    if (!std::isfinite(fx) || !std::isfinite(fy)) return glm::vec3(0.0f);
    const float ax = x - fx, ay = y - fy;
    auto wrap = [](float i, int n) {
        const long long m = (long long)(i) % n;
        return int(m < 0 ? m + n : m);
    };
    const int x0 = wrap(fx, w), x1 = (x0 + 1) % w, y0 = wrap(fy, h), y1 = (y0 + 1) % h;
    auto at = [&](int px, int py) {
        const float* p = image.data() + (size_t(py) * size_t(w) + size_t(px)) * size_t(channels);
        return channels >= 3 ? glm::vec3(p[0], p[1], p[2]) : glm::vec3(p[0]);
    };
    return (1 - ay) * ((1 - ax) * at(x0, y0) + ax * at(x1, y0)) +
           ay * ((1 - ax) * at(x0, y1) + ax * at(x1, y1));
}

} // namespace

glm::vec3 idPaletteColor(std::string_view name) {
    uint32_t hash = 2166136261u; // FNV-1a
    for (char c : name) hash = (hash ^ uint8_t(c)) * 16777619u;
    const float hue = float(hash & 0xffffu) / 65536.0f;
    const float saturation = 0.55f + 0.35f * float((hash >> 16) & 0xffu) / 255.0f;
    const float value = 0.7f + 0.3f * float(hash >> 24) / 255.0f;
    const glm::vec3 rgb = hsvToRgb(hue, saturation, value);
    return glm::round(rgb * 255.0f) / 255.0f;
}

glm::vec3 idPaletteLinear(std::string_view name) {
    const glm::vec3 c = idPaletteColor(name);
    return glm::vec3(srgbToLinear(c.x), srgbToLinear(c.y), srgbToLinear(c.z));
}

HighAttributes makeHighAttributes(const Mesh& high, std::vector<Image> textures,
                                  bool withCurvature) {
    HighAttributes a;
    a.mesh = &high;
    if (withCurvature) a.meanCurvature = vertexMeanCurvature(high);
    a.baseColorTextures = std::move(textures);
    a.baseColorTextures.resize(high.materials.size());
    a.bounds = computeBounds(high);
    for (const std::string& name : high.partNames) a.partColors.push_back(idPaletteLinear(name));
    for (const MeshMaterial& m : high.materials)
        a.materialColors.push_back(idPaletteLinear(m.name));
    return a;
}

float HighAttributes::curvatureAt(uint32_t triangle, glm::vec3 w) const {
    const uint32_t* i = &mesh->indices[3 * size_t(triangle)];
    return w.x * meanCurvature[i[0]] + w.y * meanCurvature[i[1]] + w.z * meanCurvature[i[2]];
}

glm::vec3 HighAttributes::vertexColorAt(uint32_t triangle, glm::vec3 w) const {
    if (mesh->colorSets.empty()) return glm::vec3(1.0f);
    const std::vector<glm::vec4>& c = mesh->colorSets[0];
    const uint32_t* i = &mesh->indices[3 * size_t(triangle)];
    const glm::vec3 stored(w.x * c[i[0]] + w.y * c[i[1]] + w.z * c[i[2]]);
    if (!srgbVertexColors) return stored;
    return glm::vec3(srgbToLinear(stored.x), srgbToLinear(stored.y), srgbToLinear(stored.z));
}

uint32_t HighAttributes::partOf(uint32_t triangle) const {
    return mesh->trianglePart.empty() ? 0 : mesh->trianglePart[triangle];
}

uint32_t HighAttributes::materialOf(uint32_t triangle) const {
    return mesh->triangleMaterial.empty() ? 0 : mesh->triangleMaterial[triangle];
}

glm::vec3 HighAttributes::partColorOf(uint32_t triangle) const {
    return partColors.empty() ? idPaletteLinear("") : partColors[partOf(triangle)];
}

glm::vec3 HighAttributes::materialColorOf(uint32_t triangle) const {
    return materialColors.empty() ? idPaletteLinear("") : materialColors[materialOf(triangle)];
}

glm::vec3 HighAttributes::baseColorAt(uint32_t triangle, glm::vec3 w) const {
    if (mesh->materials.empty()) return glm::vec3(1.0f);
    const uint32_t m = materialOf(triangle);
    const glm::vec3 factor(mesh->materials[m].baseColorFactor);
    const Image& texture = baseColorTextures[m];
    if (texture.empty() || mesh->uvSets.empty()) return factor;
    const std::vector<glm::vec2>& uv = mesh->uvSets[0];
    const uint32_t* i = &mesh->indices[3 * size_t(triangle)];
    return factor * sampleRepeat(texture, w.x * uv[i[0]] + w.y * uv[i[1]] + w.z * uv[i[2]]);
}

} // namespace meso
