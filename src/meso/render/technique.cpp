#include <meso/render/technique.h>

#include <meso/core/check.h>
#include <meso/render/texture.h>

#include <fmt/format.h>

#include <cctype>

namespace meso::render {

std::string parameterDefines(const TechniqueInfo& info) {
    MESO_CHECK(info.parameters.size() <= size_t(kMaxTechniqueParameters),
               "a technique has at most 16 parameters");
    std::string defines;
    for (size_t slot = 0; slot < info.parameters.size(); ++slot) {
        std::string name = info.parameters[slot].name;
        for (char& c : name) c = c == '-' ? '_' : char(std::toupper(static_cast<unsigned char>(c)));
        defines += fmt::format("#define MESO_PARAM_{} {}\n", name, slot);
    }
    return defines;
}

int parameterSlot(const TechniqueInfo& info, const std::string& name) {
    for (size_t slot = 0; slot < info.parameters.size(); ++slot)
        if (info.parameters[slot].name == name) return int(slot);
    return -1;
}

TechniqueScene techniqueScene(const LoadedScene& scene, const bool* enabled) {
    static const Image kDefaults[kMapSlotCount] = {
        defaultMapImage(TextureKind::kColor), defaultMapImage(TextureKind::kNormal),
        defaultMapImage(TextureKind::kHeight), defaultMapImage(TextureKind::kGloss)};
    TechniqueScene view;
    view.mesh = &scene.mesh;
    view.meshPath = scene.description.meshPath;
    view.meshHasNormals = !scene.normalsComputed;
    for (int s = 0; s < kMapSlotCount; ++s) {
        const bool on = scene.maps[s] && (!enabled || enabled[s]);
        view.maps[s] = on ? &*scene.maps[s] : &kDefaults[s];
    }
    return view;
}

Status Technique::checkInput(std::map<std::string, float>&, const Material&,
                             std::vector<std::string>&) const {
    return {};
}

Status Technique::prepare(const TechniqueScene&) { return {}; }

Result<TechniqueBlock> techniqueValues(const TechniqueInfo& info,
                                       const std::map<std::string, float>& given) {
    TechniqueBlock block{};
    for (size_t slot = 0; slot < info.parameters.size(); ++slot)
        parameterValue(block, int(slot)) = info.parameters[slot].defaultValue;
    for (const auto& [name, value] : given) {
        const int slot = parameterSlot(info, name);
        if (slot < 0) {
            std::string known;
            for (const TechniqueParameter& p : info.parameters)
                known += (known.empty() ? "" : ", ") + p.name;
            return usageError(fmt::format("technique '{}' has no parameter '{}' ({})", info.name,
                                          name, known.empty() ? "it has none" : "it has " + known));
        }
        const TechniqueParameter& found = info.parameters[size_t(slot)];
        if (!(value >= found.minValue && value <= found.maxValue))
            return usageError(fmt::format("parameter '{}' of technique '{}' must be in [{}, {}]",
                                          name, info.name, found.minValue, found.maxValue));
        parameterValue(block, slot) = value;
    }
    return block;
}

} // namespace meso::render
