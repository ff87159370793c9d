#include <meso/bake/bake_outputs.h>

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace meso {

namespace {

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> split(std::string_view s, char separator) {
    std::vector<std::string_view> parts;
    for (size_t start = 0;;) {
        const size_t end = s.find(separator, start);
        parts.push_back(trimmed(s.substr(start, end - start)));
        if (end == std::string_view::npos) return parts;
        start = end + 1;
    }
}

Result<PackChannel> parseChannel(std::string_view text, const std::string& where,
                                 const std::string& source) {
    PackChannel c;
    double number = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), number);
    if (error == std::errc() && end == text.data() + text.size()) {
        if (!(number >= 0 && number <= 1))
            return usageError(source,
                              fmt::format("{}: the constant {} is outside [0, 1]", where, text));
        c.constant = float(number);
        return c;
    }
    if (text.substr(0, 2) == "1-") c.inverted = true, text = trimmed(text.substr(2));
    std::string_view name = text, component;
    if (const size_t dot = text.rfind('.'); dot != std::string_view::npos)
        name = text.substr(0, dot), component = text.substr(dot + 1);
    const std::optional<BakeMap> map = parseBakeMap(name);
    if (!map) {
        std::string names;
        for (const BakeMapRow& row : bakeMapTable())
            names += std::string(names.empty() ? "" : ", ") + row.name;
        return usageError(source,
                          fmt::format("{}: '{}' is not a map (maps: {}; or a number in [0, 1])",
                                      where, name, names));
    }
    const int channels = channelCount(*map);
    if (component.empty()) {
        if (channels != 1)
            return usageError(source, fmt::format("{}: the {} map has {} channels: name one ({}.r, "
                                                  "{}.g or {}.b)",
                                                  where, name, channels, name, name, name));
    } else {
        static constexpr std::string_view kNames[] = {"r", "g", "b", "x", "y", "z"};
        const auto it = std::find(std::begin(kNames), std::end(kNames), component);
        const int index = it == std::end(kNames) ? -1 : int(it - std::begin(kNames)) % 3;
        if (index < 0 || index >= channels)
            return usageError(source, fmt::format("{}: the {} map has no channel '{}' ({})", where,
                                                  name, component,
                                                  channels == 1 ? "it has one: leave out the "
                                                                  "channel"
                                                                : "r, g, b or x, y, z"));
        c.channel = index;
    }
    c.map = map;
    return c;
}

} // namespace

Result<PackSpec> parsePackSpec(std::string_view text, const std::string& source) {
    const size_t equals = text.find('=');
    if (equals == std::string_view::npos)
        return usageError(source, fmt::format("--pack '{}' needs NAME=R,G,B[,A], e.g. "
                                              "orm=ao,roughness,metallic",
                                              text));
    PackSpec spec;
    spec.name = std::string(trimmed(text.substr(0, equals)));
    const std::string where = fmt::format("--pack {}", spec.name);
    if (spec.name.empty() || !std::all_of(spec.name.begin(), spec.name.end(), [](char ch) {
            return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
        }))
        return usageError(source,
                          fmt::format("--pack '{}': the name before '=' is a file-name word "
                                      "(letters, digits, _ and -)",
                                      text));
    const std::vector<std::string_view> parts = split(text.substr(equals + 1), ',');
    if (parts.size() > 4 || (parts.size() == 1 && parts[0].empty()))
        return usageError(source,
                          fmt::format("{}: a packed file has 1 to 4 channels (R, G, B, A), not "
                                      "{}",
                                      where, parts[0].empty() ? 0 : parts.size()));
    for (std::string_view part : parts) {
        Result<PackChannel> c = parseChannel(part, where, source);
        if (!c) return c.error();
        spec.channels.push_back(*c);
    }
    const auto colorChannel = [&](size_t i) {
        const PackChannel& c = spec.channels[i];
        return c.map && !c.inverted && c.channel == int(i) && c.map == spec.channels[0].map &&
               bakeMapRow(*c.map).content == MapContent::kColor;
    };
    spec.srgb = spec.channels.size() >= 3 && colorChannel(0) && colorChannel(1) && colorChannel(2);
    return spec;
}

std::string toString(const PackChannel& c) {
    if (!c.map) return fmt::format("{}", c.constant);
    std::string s = c.inverted ? "1-" : "";
    s += toString(*c.map);
    if (channelCount(*c.map) > 1) s += std::string(".") + "rgb"[c.channel];
    return s;
}

std::span<const EnginePreset> enginePresets() {
    static const std::vector<EnginePreset> kPresets = {
        {"unreal",
         "T_",
         GreenConvention::kDirectX,
         {{"_BC", "base-color"},
          {"_N", "normal"},
          {"_ORM", "ao,roughness,metallic"},
          {"_E", "emissive"}},
         false,
         "Unreal Engine documentation: Recommended Asset Naming Conventions; Texture Format "
         "Support and Settings"},
        {"unity-urp",
         "",
         GreenConvention::kOpenGl,
         {{"_BaseMap", "base-color.r,base-color.g,base-color.b,opacity"},
          {"_Normal", "normal"},
          {"_MetallicSmoothness", "metallic,metallic,metallic,1-roughness"},
          {"_Occlusion", "ao"},
          {"_Emission", "emissive"}},
         false,
         "Unity manual: URP Lit Shader (Metallic map: metallic in R, smoothness in A)"},
        {"unity-hdrp",
         "",
         GreenConvention::kOpenGl,
         {{"_BaseMap", "base-color.r,base-color.g,base-color.b,opacity"},
          {"_Normal", "normal"},
          {"_MaskMap", "metallic,ao,1,1-roughness"},
          {"_Emission", "emissive"}},
         false,
         "Unity manual: HDRP Mask and Detail maps (R metallic, G ambient occlusion, B detail "
         "mask, A smoothness)"},
        {"godot",
         "",
         GreenConvention::kOpenGl,
         {{"_albedo", "base-color.r,base-color.g,base-color.b,opacity"},
          {"_normal", "normal"},
          {"_orm", "ao,roughness,metallic"},
          {"_emission", "emissive"}},
         false,
         "Godot documentation: Standard Material 3D and ORM Material 3D"},
        {"gltf",
         "",
         GreenConvention::kOpenGl,
         {{"_baseColor", "base-color.r,base-color.g,base-color.b,opacity"},
          {"_normal", "normal"},
          {"_occlusionRoughnessMetallic", "ao,roughness,metallic"},
          {"_emissive", "emissive"}},
         true,
         "glTF 2.0 specification, 3.9 Materials"},
    };
    return kPresets;
}

const EnginePreset* findEnginePreset(std::string_view name) {
    for (const EnginePreset& p : enginePresets())
        if (name == p.name) return &p;
    return nullptr;
}

std::vector<std::string> enginePresetNames() {
    std::vector<std::string> names{"none"};
    for (const EnginePreset& p : enginePresets()) names.push_back(p.name);
    return names;
}

std::string enginePresetsMarkdown() {
    std::string out = "| preset | file (OUT = crate.png) | R, G, B, A | colour space | green | "
                      "source |\n|---|---|---|---|---|---|\n";
    for (const EnginePreset& p : enginePresets()) {
        bool first = true;
        for (const EngineFile& f : p.files) {
            const std::optional<BakeMap> map = parseBakeMap(f.channels);
            const Result<PackSpec> pack = parsePackSpec(std::string("p=") + f.channels);
            const bool srgb = map ? isColorMap(*map) : pack && pack->srgb;
            const bool normal = map == BakeMap::kNormal;
            out += fmt::format(
                "| {} | `{}crate{}.png` | {} | {} | {} | {} |\n",
                first ? fmt::format("`{}`", p.name) : "", p.prefix, f.suffix, f.channels,
                srgb ? "sRGB" : "linear",
                normal ? (p.green == GreenConvention::kDirectX ? "−Y (DirectX)" : "+Y (OpenGL)")
                       : "",
                first ? p.source : "");
            first = false;
        }
        if (p.gltf) out += "| | `crate.gltf` | the low mesh, every file bound | | | |\n";
    }
    return out;
}

Image composePackedImage(const PackSpec& pack, int width, int height,
                         const std::function<const Image&(BakeMap)>& mapImage) {
    const int channels = int(pack.channels.size());
    Image out(width, height, channels);
    const size_t texels = size_t(width) * size_t(height);
    for (int c = 0; c < channels; ++c) {
        const PackChannel& source = pack.channels[size_t(c)];
        float* dst = out.data() + c;
        if (!source.map) {
            for (size_t t = 0; t < texels; ++t) dst[t * size_t(channels)] = source.constant;
            continue;
        }
        const Image& image = mapImage(*source.map);
        const float* src = image.data() + source.channel;
        const size_t stride = size_t(image.channels());
        for (size_t t = 0; t < texels; ++t) {
            const float v = std::clamp(src[t * stride], 0.0f, 1.0f);
            dst[t * size_t(channels)] = source.inverted ? 1.0f - v : v;
        }
    }
    return out;
}

} // namespace meso
