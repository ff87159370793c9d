#include <meso/render/technique.h>

#include <fmt/format.h>

namespace meso::render {

Result<TechniqueBlock> techniqueValues(const TechniqueInfo& info,
                                       const std::map<std::string, float>& given) {
    TechniqueBlock block{};
    for (const TechniqueParameter& p : info.parameters)
        block.values[p.slot / 4][p.slot % 4] = p.defaultValue;
    for (const auto& [name, value] : given) {
        const TechniqueParameter* found = nullptr;
        for (const TechniqueParameter& p : info.parameters)
            if (p.name == name) found = &p;
        Error error;
        error.code = ExitCode::kUsage;
        if (!found) {
            std::string known;
            for (const TechniqueParameter& p : info.parameters)
                known += (known.empty() ? "" : ", ") + p.name;
            error.problem = fmt::format("technique '{}' has no parameter '{}' ({})", info.name,
                                        name, known.empty() ? "it has none" : "it has " + known);
            return error;
        }
        if (!(value >= found->minValue && value <= found->maxValue)) {
            error.problem = fmt::format("parameter '{}' of technique '{}' must be in [{}, {}]",
                                        name, info.name, found->minValue, found->maxValue);
            return error;
        }
        block.values[found->slot / 4][found->slot % 4] = value;
    }
    return block;
}

} // namespace meso::render
