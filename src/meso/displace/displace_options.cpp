#include <meso/displace/displace_options.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace meso {
namespace {

void clampSteps(const char* name, int& steps, std::vector<std::string>& warnings) {
    int clamped = std::clamp(steps, kMinStepCount, kMaxStepCount);
    if (clamped != steps) {
        warnings.push_back(fmt::format("{} {} is outside [{}, {}]; using {}", name, steps,
                                       kMinStepCount, kMaxStepCount, clamped));
        steps = clamped;
    }
}

} // namespace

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

Status checkDisplaceOptions(DisplaceTechnique technique, DisplaceOptions& options,
                            bool meshHasNormals, const std::string& meshPath,
                            std::vector<std::string>& warnings) {
    const char* name = displaceTechniqueName(technique);
    if (options.heightMapPath.empty())
        return inputError("", fmt::format("technique '{}' needs a height map (--height)", name));
    if (!std::isfinite(options.heightScaleMeshUnits) || options.heightScaleMeshUnits <= 0)
        return inputError(
            options.heightMapPath,
            fmt::format("height scale must be positive, got {}", options.heightScaleMeshUnits));
    MESO_TRY(checkDisplaceMesh(technique, meshHasNormals, meshPath));
    clampSteps("--min-steps", options.minSteps, warnings);
    clampSteps("--max-steps", options.maxSteps, warnings);
    clampSteps("--binary-steps", options.binarySteps, warnings);
    clampSteps("--shadow-steps", options.shadowSteps, warnings);
    if (options.minSteps > options.maxSteps) {
        warnings.push_back(fmt::format("--min-steps {} exceeds --max-steps {}; using {} for both",
                                       options.minSteps, options.maxSteps, options.maxSteps));
        options.minSteps = options.maxSteps;
    }
    return {};
}

Status checkDisplaceParameters(DisplaceTechnique technique, std::map<std::string, float>& values,
                               float heightScaleMeshUnits, std::vector<std::string>& warnings) {
    if (!std::isfinite(heightScaleMeshUnits) || heightScaleMeshUnits <= 0) {
        Error error =
            inputError("", fmt::format("technique '{}' needs a positive height scale "
                                       "(--height-scale), got {}",
                                       displaceTechniqueName(technique), heightScaleMeshUnits));
        error.code = ExitCode::kUsage;
        return error;
    }
    auto clampValue = [&](const char* name, int lo, int hi) {
        auto it = values.find(name);
        if (it == values.end()) return;
        float clamped = std::clamp(std::round(it->second), float(lo), float(hi));
        if (!(clamped == it->second)) {
            warnings.push_back(fmt::format("{} {} is outside [{}, {}]; using {}", name, it->second,
                                           lo, hi, clamped));
            it->second = clamped;
        }
    };
    clampValue("min-steps", kMinStepCount, kMaxStepCount);
    clampValue("max-steps", kMinStepCount, kMaxStepCount);
    clampValue("binary-steps", 0, 32);
    clampValue("shadow-steps", kMinStepCount, kMaxStepCount);
    return {};
}

Status checkDisplaceMesh(DisplaceTechnique technique, bool meshHasNormals,
                         const std::string& meshPath) {
    if ((technique == DisplaceTechnique::kShell || technique == DisplaceTechnique::kTessellation) &&
        !meshHasNormals)
        return inputError(meshPath, fmt::format("technique '{}' needs vertex normals, and the "
                                                "mesh has none",
                                                displaceTechniqueName(technique)));
    return {};
}

} // namespace meso
