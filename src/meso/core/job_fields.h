// The options of a job (a bake, a conversion, ...) declared once, as a table of fields: each
// field's key is both the subcommand's long flag (without "--") and the job's JSON key, so a
// run saved as JSON replays exactly and a manifest names options as the command line does.
// The CLI adds its options from the same table (apps/meso/job_options.h).
#pragma once

#include <meso/core/result.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace meso {

template <class Job>
struct JobField {
    // nlohmann::json: a structured option (a list of objects, such as a bake's groups), which
    // the command line takes as a JSON file or inline JSON text.
    using Member = std::variant<std::string Job::*, std::vector<std::string> Job::*, int Job::*,
                                float Job::*, double Job::*, bool Job::*, nlohmann::json Job::*>;
    const char* key; // long flag without "--" and JSON key, e.g. "max-front"
    Member member;
    const char* help;                      // one line for --help
    std::vector<std::string> choices = {}; // the values a string field accepts; empty: any
    bool isPath = false;                   // a file path: resolved against the job file's folder
    bool positional = false;               // the command line takes it without a flag
    const char* shortFlag = nullptr;       // e.g. "-o"
};

template <class Job>
using JobFields = std::span<const JobField<Job>>;

// `choices` with `first` in front, e.g. "auto" before a list of formats.
inline std::vector<std::string> withFirstChoice(std::string first,
                                                std::vector<std::string> choices) {
    choices.insert(choices.begin(), std::move(first));
    return choices;
}

// The job as JSON, every field written (defaults too), paths relative to `baseDir` where it
// is not empty (so the file can move with its inputs).
template <class Job>
nlohmann::json jobToJson(const Job& job, JobFields<Job> fields,
                         const std::filesystem::path& baseDir = {});

// Sets the fields `json` names (an object) on `job`; paths resolve against `baseDir`. Keys in
// `ignored` are skipped (a manifest's "command"). Errors (usage, naming `source`): not an
// object, an unknown key (with the nearest known one), a value of the wrong type, a string
// outside the field's choices.
template <class Job>
Status applyJobJson(Job& job, const nlohmann::json& json, JobFields<Job> fields,
                    const std::string& source, const std::filesystem::path& baseDir,
                    std::span<const std::string> ignored = {});

// A usage error unless every string field with choices holds one of them (for jobs built in
// code, where no parser checked them).
template <class Job>
Status checkJobChoices(const Job& job, JobFields<Job> fields, const std::string& source = {});

// Reads a job file (JSON) onto `job` with applyJobJson, relative paths against its folder.
template <class Job>
Status readJobFile(Job& job, const std::string& path, JobFields<Job> fields);

// Writes `job` as a JSON file atomically, paths relative to the file's folder.
template <class Job>
Status writeJobFile(const Job& job, const std::string& path, JobFields<Job> fields);

namespace detail {

nlohmann::json pathToJson(const std::string& path, const std::filesystem::path& baseDir);
std::string pathFromJson(const std::string& path, const std::filesystem::path& baseDir);
Status checkJobKey(const std::string& key, std::span<const std::string> known,
                   const std::string& source);
Error jobTypeError(const std::string& key, const char* expected, const std::string& source);
Error jobChoiceError(const std::string& key, const std::string& value,
                     std::span<const std::string> choices, const std::string& source);
Result<nlohmann::json> readJsonFile(const std::string& path);
Status writeJsonFile(const std::string& path, const nlohmann::json& json);

} // namespace detail

template <class Job>
nlohmann::json jobToJson(const Job& job, JobFields<Job> fields,
                         const std::filesystem::path& baseDir) {
    nlohmann::json j = nlohmann::json::object();
    for (const JobField<Job>& f : fields)
        std::visit(
            [&](auto member) {
                using T = std::remove_cvref_t<decltype(job.*member)>;
                if constexpr (std::is_same_v<T, std::string>)
                    j[f.key] = f.isPath ? detail::pathToJson(job.*member, baseDir)
                                        : nlohmann::json(job.*member);
                else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
                    nlohmann::json list = nlohmann::json::array();
                    for (const std::string& s : job.*member)
                        list.push_back(f.isPath ? detail::pathToJson(s, baseDir)
                                                : nlohmann::json(s));
                    j[f.key] = list;
                } else
                    j[f.key] = job.*member;
            },
            f.member);
    return j;
}

template <class Job>
Status applyJobJson(Job& job, const nlohmann::json& json, JobFields<Job> fields,
                    const std::string& source, const std::filesystem::path& baseDir,
                    std::span<const std::string> ignored) {
    if (!json.is_object()) return usageError(source, "a job is a JSON object of options");
    std::vector<std::string> known(ignored.begin(), ignored.end());
    for (const JobField<Job>& f : fields) known.push_back(f.key);
    for (const auto& entry : json.items()) {
        // Named references, not structured bindings: lambdas below capture them (clang 14).
        const std::string& key = entry.key();
        const nlohmann::json& value = entry.value();
        if (Status s = detail::checkJobKey(key, known, source); !s) return s;
        const JobField<Job>* field = nullptr;
        for (const JobField<Job>& f : fields)
            if (key == f.key) field = &f;
        if (!field) continue; // an ignored key
        Status applied = std::visit(
            [&](auto member) -> Status {
                using T = std::remove_cvref_t<decltype(job.*member)>;
                auto checkChoice = [&](const std::string& v) -> Status {
                    if (field->choices.empty()) return {};
                    for (const std::string& c : field->choices)
                        if (c == v) return {};
                    return detail::jobChoiceError(key, v, field->choices, source);
                };
                if constexpr (std::is_same_v<T, std::string>) {
                    if (!value.is_string()) return detail::jobTypeError(key, "a string", source);
                    const std::string v = value.template get<std::string>();
                    if (Status s = checkChoice(v); !s) return s;
                    job.*member = field->isPath ? detail::pathFromJson(v, baseDir) : v;
                } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
                    // One value stands for a list of one, as a flag given once does.
                    const nlohmann::json list =
                        value.is_array() ? value : nlohmann::json::array({value});
                    std::vector<std::string> values;
                    for (const nlohmann::json& item : list) {
                        if (!item.is_string())
                            return detail::jobTypeError(key, "a string or a list of strings",
                                                        source);
                        const std::string v = item.template get<std::string>();
                        if (Status s = checkChoice(v); !s) return s;
                        values.push_back(field->isPath ? detail::pathFromJson(v, baseDir) : v);
                    }
                    job.*member = std::move(values);
                } else if constexpr (std::is_same_v<T, nlohmann::json>) {
                    if (!value.is_array()) return detail::jobTypeError(key, "a list", source);
                    job.*member = value;
                } else if constexpr (std::is_same_v<T, bool>) {
                    if (!value.is_boolean())
                        return detail::jobTypeError(key, "true or false", source);
                    job.*member = value.template get<bool>();
                } else if constexpr (std::is_same_v<T, int>) {
                    if (!value.is_number_integer())
                        return detail::jobTypeError(key, "an integer", source);
                    job.*member = value.template get<int>();
                } else {
                    if (!value.is_number()) return detail::jobTypeError(key, "a number", source);
                    job.*member = value.template get<T>();
                }
                return {};
            },
            field->member);
        if (!applied) return applied;
    }
    return {};
}

template <class Job>
Status checkJobChoices(const Job& job, JobFields<Job> fields, const std::string& source) {
    for (const JobField<Job>& f : fields) {
        if (f.choices.empty()) continue;
        std::vector<std::string> values;
        if (auto* one = std::get_if<std::string Job::*>(&f.member))
            values.push_back(job.**one);
        else if (auto* list = std::get_if<std::vector<std::string> Job::*>(&f.member))
            values = job.**list;
        for (const std::string& v : values)
            if (std::find(f.choices.begin(), f.choices.end(), v) == f.choices.end())
                return detail::jobChoiceError(f.key, v, f.choices, source);
    }
    return {};
}

template <class Job>
Status readJobFile(Job& job, const std::string& path, JobFields<Job> fields) {
    Result<nlohmann::json> json = detail::readJsonFile(path);
    if (!json) return json.error();
    const std::filesystem::path base = std::filesystem::path(path).parent_path();
    return applyJobJson(job, *json, fields, path, base);
}

template <class Job>
Status writeJobFile(const Job& job, const std::string& path, JobFields<Job> fields) {
    const std::filesystem::path base =
        std::filesystem::absolute(std::filesystem::path(path)).parent_path();
    return detail::writeJsonFile(path, jobToJson(job, fields, base));
}

} // namespace meso
