#include <meso/io/mesh/mtl_reader.h>

#include <meso/io/text_scan.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>

namespace meso {

namespace {

std::optional<double> toNumber(std::string_view word) {
    double value = 0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (error != std::errc() || end != word.data() + word.size()) return std::nullopt;
    return value;
}

// A texture statement's options and file name (the last word). -o and -s take one to three
// numbers (u, v, w); -bm one, kept in `bumpScale`; other options are skipped with their numbers.
MaterialTexture parseTexture(TextScanner& scan, const std::string& folder, float* bumpScale) {
    MaterialTexture t;
    std::string_view name;
    glm::vec2 offset(0.0f), scale(1.0f);
    std::string_view option;
    int component = 0;
    for (std::string_view w = scan.word(); !w.empty(); w = scan.word()) {
        if (w.size() > 1 && w[0] == '-' && !toNumber(w)) {
            option = w, component = 0;
            continue;
        }
        const std::optional<double> value = toNumber(w);
        if (!option.empty() && value) {
            if (option == "-o" && component < 2) offset[component] = float(*value);
            if (option == "-s" && component < 2) scale[component] = float(*value);
            if (option == "-bm" && component == 0 && bumpScale) *bumpScale = float(*value);
            ++component;
            continue;
        }
        option = {};
        name = w;
    }
    if (name.empty()) return t;
    t.path = (std::filesystem::path(folder) / std::string(name)).lexically_normal().string();
    // MTL's offset and scale act on v-up UVs; MaterialTexture's on glTF's v-down ones.
    t.scale = scale;
    t.offset = glm::vec2(offset.x, 1.0f - scale.y - offset.y);
    return t;
}

bool readVec3(TextScanner& scan, glm::vec3& out) {
    double rgb[3];
    if (!scan.number(rgb[0])) return false;
    // One number is a grey.
    if (!scan.number(rgb[1]))
        rgb[1] = rgb[2] = rgb[0];
    else if (!scan.number(rgb[2]))
        return false;
    out = glm::vec3(float(rgb[0]), float(rgb[1]), float(rgb[2]));
    return true;
}

} // namespace

std::vector<MeshMaterial> parseMtl(std::span<const char> text, const std::string& folder) {
    std::vector<MeshMaterial> materials;
    // Per material: Pr seen (else roughness comes from Ns), norm seen (it wins over map_Bump).
    std::vector<uint8_t> hasPr, hasNorm;
    std::vector<float> specularExponent;
    TextScanner scan(text);
    while (scan.nextLine()) {
        std::string_view keyword = scan.word();
        if (keyword == "newmtl") {
            MeshMaterial m;
            m.name = std::string(scan.rest());
            m.metallicFactor = 0;
            materials.push_back(std::move(m));
            hasPr.push_back(0), hasNorm.push_back(0), specularExponent.push_back(-1);
            continue;
        }
        if (materials.empty()) continue;
        MeshMaterial& m = materials.back();
        double value = 0;
        glm::vec3 rgb;
        if (keyword == "Kd") {
            if (readVec3(scan, rgb)) m.baseColorFactor = glm::vec4(rgb, m.baseColorFactor.w);
        } else if (keyword == "d" || keyword == "Tr") {
            if (scan.number(value)) m.baseColorFactor.w = float(keyword == "d" ? value : 1 - value);
        } else if (keyword == "Pm") {
            if (scan.number(value)) m.metallicFactor = float(value);
        } else if (keyword == "Pr") {
            if (scan.number(value)) m.roughnessFactor = float(value), hasPr.back() = 1;
        } else if (keyword == "Ns") {
            if (scan.number(value)) specularExponent.back() = float(value);
        } else if (keyword == "Ke") {
            if (readVec3(scan, rgb)) m.emissiveFactor = rgb;
        } else if (keyword == "map_Kd") {
            m.baseColorTexture = parseTexture(scan, folder, nullptr);
        } else if (keyword == "map_Pm") {
            m.metallicTexture = parseTexture(scan, folder, nullptr);
        } else if (keyword == "map_Pr") {
            m.roughnessTexture = parseTexture(scan, folder, nullptr);
        } else if (keyword == "map_Ke") {
            m.emissiveTexture = parseTexture(scan, folder, nullptr);
            // A texture without Ke shows as given (Blender exports Ke 1 1 1 with it).
            if (m.emissiveFactor == glm::vec3(0.0f)) m.emissiveFactor = glm::vec3(1.0f);
        } else if (keyword == "map_d") {
            m.opacityTexture = parseTexture(scan, folder, nullptr);
        } else if (keyword == "norm" ||
                   ((keyword == "map_Bump" || keyword == "map_bump" || keyword == "bump") &&
                    !hasNorm.back())) {
            float scale = 1;
            m.normalTexture = parseTexture(scan, folder, &scale);
            m.normalScale = scale;
            if (keyword == "norm") hasNorm.back() = 1;
        }
    }
    for (MeshMaterial& m : materials) // transparency, as Blender's importer sets it up
        if (m.baseColorFactor.w < 1 || !m.opacityTexture.empty()) m.alphaMode = AlphaMode::kBlend;
    for (size_t i = 0; i < materials.size(); ++i)
        if (!hasPr[i] && specularExponent[i] >= 0)
            materials[i].roughnessFactor =
                1.0f - std::sqrt(std::clamp(specularExponent[i], 0.0f, 1000.0f) / 1000.0f);
    return materials;
}

} // namespace meso
