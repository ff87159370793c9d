#include <meso_support/displace/displace_technique.h>

#include <algorithm>

namespace meso {

const std::vector<std::string>& displaceTechniqueNames() {
    static const std::vector<std::string> names{
        "ground-truth", "parallax", "steep", "pom", "relief", "maxmip", "tessellation", "shell"};
    return names;
}

std::optional<DisplaceTechnique> displaceTechniqueFromName(const std::string& name) {
    const auto& names = displaceTechniqueNames();
    auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) return std::nullopt;
    return DisplaceTechnique(it - names.begin());
}

const char* displaceTechniqueName(DisplaceTechnique technique) {
    return displaceTechniqueNames()[size_t(technique)].c_str();
}

bool usesSteps(DisplaceTechnique technique) {
    switch (technique) {
    case DisplaceTechnique::kSteep:
    case DisplaceTechnique::kPom:
    case DisplaceTechnique::kRelief:
    case DisplaceTechnique::kMaxMip:
    case DisplaceTechnique::kShell: return true;
    default: return false;
    }
}

} // namespace meso
