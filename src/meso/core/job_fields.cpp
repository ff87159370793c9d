#include <meso/core/job_fields.h>

#include <meso/core/atomic_file.h>
#include <meso/core/text.h>

#include <fmt/format.h>

#include <fstream>
#include <sstream>

namespace meso::detail {

nlohmann::json pathToJson(const std::string& path, const std::filesystem::path& baseDir) {
    if (path.empty() || baseDir.empty()) return path;
    return std::filesystem::absolute(path).lexically_proximate(baseDir).generic_string();
}

std::string pathFromJson(const std::string& path, const std::filesystem::path& baseDir) {
    const std::filesystem::path p(path);
    if (path.empty() || baseDir.empty() || p.is_absolute()) return path;
    return (baseDir / p).lexically_normal().string();
}

Status checkJobKey(const std::string& key, std::span<const std::string> known,
                   const std::string& source) {
    std::string nearest;
    size_t distance = std::string::npos;
    for (const std::string& k : known) {
        if (k == key) return {};
        if (const size_t d = editDistance(k, key); d < distance) distance = d, nearest = k;
    }
    std::string problem = fmt::format("unknown option '{}'", key);
    if (distance <= 3) problem += fmt::format("; did you mean '{}'?", nearest);
    return usageError(source, problem);
}

Error jobTypeError(const std::string& key, const char* expected, const std::string& source) {
    return usageError(source, fmt::format("option '{}' takes {}", key, expected));
}

Error jobChoiceError(const std::string& key, const std::string& value,
                     std::span<const std::string> choices, const std::string& source) {
    std::string list, nearest;
    size_t distance = std::string::npos;
    for (const std::string& c : choices) {
        list += (list.empty() ? "" : "|") + c;
        if (const size_t d = editDistance(c, value); d < distance) distance = d, nearest = c;
    }
    std::string problem = fmt::format("option '{}': '{}' is not one of {}", key, value, list);
    if (distance <= 3) problem += fmt::format("; did you mean '{}'?", nearest);
    return usageError(source, problem);
}

Result<nlohmann::json> readJsonFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return inputError(path, "cannot open the file");
    std::ostringstream text;
    text << in.rdbuf();
    nlohmann::json json = nlohmann::json::parse(text.str(), nullptr, false);
    if (json.is_discarded()) return inputError(path, "is not valid JSON");
    return json;
}

Status writeJsonFile(const std::string& path, const nlohmann::json& json) {
    const std::string text = json.dump(2) + "\n";
    return writeFileAtomically(path, std::span<const char>(text.data(), text.size()));
}

} // namespace meso::detail
