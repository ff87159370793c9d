#include <meso/bake/high_attributes.h>

#include <meso/mesh/curvature.h>
#include <meso/tangent/tangent_space.h>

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

// Bilinear, repeating, at a v-up UV (mesh.h) over texel centres: RGBA, a grey image's value in
// RGB, alpha 1 where the image has none (a two-channel image is grey and alpha).
glm::vec4 sampleRepeat(const Image& image, glm::vec2 uv) {
    const int w = image.width(), h = image.height(), channels = image.channels();
    const float x = uv.x * float(w) - 0.5f, y = (1.0f - uv.y) * float(h) - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    if (!std::isfinite(fx) || !std::isfinite(fy)) return glm::vec4(0.0f);
    const float ax = x - fx, ay = y - fy;
    auto wrap = [](float i, int n) {
        const long long m = (long long)(i) % n;
        return int(m < 0 ? m + n : m);
    };
    const int x0 = wrap(fx, w), x1 = (x0 + 1) % w, y0 = wrap(fy, h), y1 = (y0 + 1) % h;
    auto at = [&](int px, int py) {
        const float* p = image.data() + (size_t(py) * size_t(w) + size_t(px)) * size_t(channels);
        switch (channels) {
        case 1: return glm::vec4(p[0], p[0], p[0], 1.0f);
        case 2: return glm::vec4(p[0], p[0], p[0], p[1]);
        case 3: return glm::vec4(p[0], p[1], p[2], 1.0f);
        default: return glm::vec4(p[0], p[1], p[2], p[3]);
        }
    };
    return (1 - ay) * ((1 - ax) * at(x0, y0) + ax * at(x1, y0)) +
           ay * ((1 - ax) * at(x0, y1) + ax * at(x1, y1));
}

// The UV of `texture` at a hit: its UV set (the first where the mesh lacks it), moved by
// KHR_texture_transform, which acts on glTF's v-down UVs.
glm::vec2 textureUv(const Mesh& mesh, const MaterialTexture& texture, uint32_t triangle,
                    glm::vec3 w) {
    const size_t set = size_t(texture.uvSet) < mesh.uvSets.size() ? size_t(texture.uvSet) : 0;
    const std::vector<glm::vec2>& uv = mesh.uvSets[set];
    const uint32_t* i = &mesh.indices[3 * size_t(triangle)];
    const glm::vec2 at = w.x * uv[i[0]] + w.y * uv[i[1]] + w.z * uv[i[2]];
    if (!texture.transformed()) return at;
    const glm::vec2 down = glm::vec2(at.x, 1.0f - at.y) * texture.scale;
    const float c = std::cos(texture.rotation), s = std::sin(texture.rotation);
    const glm::vec2 moved =
        texture.offset + glm::vec2(c * down.x - s * down.y, s * down.x + c * down.y);
    return glm::vec2(moved.x, 1.0f - moved.y);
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

HighAttributes makeHighAttributes(const Mesh& high, std::vector<MaterialImages> images,
                                  bool withCurvature, bool withNormalFrames) {
    HighAttributes a;
    a.mesh = &high;
    if (withCurvature) a.meanCurvature = vertexMeanCurvature(high);
    a.materialImages = std::move(images);
    a.materialImages.resize(high.materials.size());
    const bool anyNormalImage =
        std::any_of(a.materialImages.begin(), a.materialImages.end(),
                    [](const MaterialImages& m) { return !m.normal.empty(); });
    if (withNormalFrames && anyNormalImage && high.hasUvs()) {
        const std::vector<glm::vec3> computed =
            high.hasNormals() ? std::vector<glm::vec3>() : computeVertexNormals(high);
        TangentMeshView view;
        view.positions = high.positions;
        view.normals = high.hasNormals() ? std::span<const glm::vec3>(high.normals) : computed;
        view.uvs = high.uvSets[0];
        view.indices = high.indices;
        // A degenerate UV layout still gets MikkTSpace's fallback frames; only NaNs fail, and
        // the reader rejected those.
        if (Result<std::vector<glm::vec4>> t =
                computeCornerTangents(view, TangentMethod::kMikkTSpace))
            a.cornerTangents = std::move(*t);
    }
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
    return materialAt(triangle, w, kChannelBaseColor).baseColor;
}

MaterialSample HighAttributes::materialAt(uint32_t triangle, glm::vec3 w, unsigned channels) const {
    MaterialSample out;
    if (mesh->materials.empty()) return out;
    const uint32_t m = materialOf(triangle);
    const MeshMaterial& material = mesh->materials[m];
    const MaterialImages& images = materialImages[m];
    const bool uvs = mesh->hasUvs();
    // A texture's RGBA at the hit, or `none` where the material has none.
    auto texel = [&](const Image& image, const MaterialTexture& texture, glm::vec4 none) {
        if (image.empty() || !uvs) return none;
        return sampleRepeat(image, textureUv(*mesh, texture, triangle, w));
    };
    const glm::vec4 one(1.0f);
    if (channels & (kChannelBaseColor | kChannelOpacity)) {
        const glm::vec4 base = texel(images.baseColor, material.baseColorTexture, one);
        out.baseColor = glm::vec3(material.baseColorFactor) * glm::vec3(base);
        // map_d's alpha where it has one, else its first channel.
        const glm::vec4 d = texel(images.opacity, material.opacityTexture, one);
        const float mapD =
            images.opacity.channels() == 2 || images.opacity.channels() == 4 ? d.w : d.x;
        // glTF's OPAQUE ignores alpha (the readers mark OBJ and FBX materials with d < 1 or an
        // opacity texture as BLEND).
        out.opacity = material.alphaMode == AlphaMode::kOpaque
                          ? 1.0f
                          : material.baseColorFactor.w * base.w * mapD;
        if (vertexColorsTintBaseColor && !mesh->colorSets.empty()) {
            const std::vector<glm::vec4>& c = mesh->colorSets[0];
            const uint32_t* i = &mesh->indices[3 * size_t(triangle)];
            const glm::vec4 tint = w.x * c[i[0]] + w.y * c[i[1]] + w.z * c[i[2]];
            out.baseColor *= glm::vec3(tint);
            if (material.alphaMode != AlphaMode::kOpaque) out.opacity *= tint.w;
        }
    }
    if (channels & (kChannelRoughness | kChannelMetallic)) {
        const glm::vec4 mr =
            texel(images.metallicRoughness, material.metallicRoughnessTexture, one);
        out.roughness = material.roughnessFactor * mr.y *
                        texel(images.roughness, material.roughnessTexture, one).x;
        out.metallic = material.metallicFactor * mr.z *
                       texel(images.metallic, material.metallicTexture, one).x;
    }
    if (channels & kChannelEmissive)
        out.emissive = material.emissiveFactor *
                       glm::vec3(texel(images.emissive, material.emissiveTexture, one));
    if ((channels & kChannelOcclusion) && !images.occlusion.empty() && uvs)
        out.occlusion =
            1.0f + material.occlusionStrength *
                       (texel(images.occlusion, material.occlusionTexture, one).x - 1.0f);
    return out;
}

glm::vec3 HighAttributes::texturedNormal(uint32_t triangle, glm::vec3 w, glm::vec3 normal) const {
    if (cornerTangents.empty() || mesh->materials.empty()) return normal;
    const uint32_t m = materialOf(triangle);
    const Image& image = materialImages[m].normal;
    if (image.empty()) return normal;
    const MeshMaterial& material = mesh->materials[m];
    const glm::vec4 encoded =
        sampleRepeat(image, textureUv(*mesh, material.normalTexture, triangle, w));
    glm::vec3 t(2.0f * encoded.x - 1.0f, 2.0f * encoded.y - 1.0f, 0.0f);
    // Two channels (RG, BC5-style): z rebuilt; three or more: stored.
    t.z = image.channels() >= 3 ? 2.0f * encoded.z - 1.0f
                                : std::sqrt(std::max(0.0f, 1.0f - t.x * t.x - t.y * t.y));
    t.x *= material.normalScale, t.y *= material.normalScale;
    const glm::vec4* c = &cornerTangents[3 * size_t(triangle)];
    const glm::vec3 tangent = w.x * glm::vec3(c[0]) + w.y * glm::vec3(c[1]) + w.z * glm::vec3(c[2]);
    const float sign = c[0].w < 0 ? -1.0f : 1.0f;
    const glm::vec3 bitangent = sign * glm::cross(normal, tangent);
    const glm::vec3 n = t.x * tangent + t.y * bitangent + t.z * normal;
    const float length = glm::length(n);
    return length > 0 && std::isfinite(length) ? n / length : normal;
}

} // namespace meso
