// The options of a job (a bake, a conversion, ...) declared once, as a table of fields: each
// field's key is both the subcommand's long flag (without "--") and the job's JSON key, so a
// run saved as JSON replays exactly and a manifest names options as the command line does.
// The CLI adds its options from the same table (apps/meso/job_options.h).
#pragma once

#include <meso/core/named_values.h>
#include <meso/core/result.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace meso {

// An option given as text and held typed: an enum by its name (choiceField), several
// (choiceListField), or a value parsed from text, such as a padding of "16" or "full"
// (textField). The text exists only at the edge: the job holds the value.
template <class Job>
struct TextMember {
    std::vector<std::string> choices; // the names it takes (--help lists them); empty: any text
    bool list = false;                // takes several values, as a flag given several times
    std::function<std::vector<std::string>(const Job&)> format; // the value as text
    // Sets the value from its text (choices already checked): the problem, a sentence naming
    // the flag ("--padding takes ..."), or "" once set.
    std::function<std::string(Job&, std::span<const std::string>)> parse;
};

template <class Job>
struct JobField {
    // nlohmann::json: a structured option (a list of objects, such as a bake's groups), which
    // the command line takes as a JSON file or inline JSON text.
    using Member =
        std::variant<std::string Job::*, std::vector<std::string> Job::*, int Job::*, float Job::*,
                     double Job::*, bool Job::*, nlohmann::json Job::*, TextMember<Job>>;
    const char* key; // long flag without "--" and JSON key, e.g. "max-front"
    Member member;
    const char* help;                // one line for --help
    bool isPath = false;             // a file path: resolved against the job file's folder
    bool positional = false;         // the command line takes it without a flag
    const char* shortFlag = nullptr; // e.g. "-o"
};

template <class Job>
using JobFields = std::span<const JobField<Job>>;

// A field holding one of `names`' values.
template <class Job, class T>
TextMember<Job> choiceField(T Job::*member, NamedValues<T> names) {
    TextMember<Job> m;
    m.choices = namesOf(names);
    m.format = [member, names](const Job& job) {
        return std::vector<std::string>{nameOf(names, job.*member)};
    };
    m.parse = [member, names](Job& job, std::span<const std::string> text) {
        job.*member = *valueNamed(names, text.front());
        return std::string();
    };
    return m;
}

// A field holding a list of `names`' values.
template <class Job, class T>
TextMember<Job> choiceListField(std::vector<T> Job::*member, NamedValues<T> names) {
    TextMember<Job> m;
    m.choices = namesOf(names);
    m.list = true;
    m.format = [member, names](const Job& job) {
        std::vector<std::string> text;
        for (const T& v : job.*member) text.push_back(nameOf(names, v));
        return text;
    };
    m.parse = [member, names](Job& job, std::span<const std::string> text) {
        std::vector<T> values;
        for (const std::string& t : text) values.push_back(*valueNamed(names, t));
        job.*member = std::move(values);
        return std::string();
    };
    return m;
}

// A field holding a value that `parse` reads from text (its error's problem, naming the flag,
// is the message) and `format` writes back as `parse` reads it.
template <class Job, class T, class Parse, class Format>
TextMember<Job> textField(T Job::*member, Parse parse, Format format) {
    TextMember<Job> m;
    m.format = [member, format](const Job& job) {
        return std::vector<std::string>{format(job.*member)};
    };
    m.parse = [member, parse](Job& job, std::span<const std::string> text) {
        Result<T> value = parse(text.front());
        if (!value) return value.error().problem;
        job.*member = std::move(*value);
        return std::string();
    };
    return m;
}

// A list field whose items `parse` reads from text and `format` writes back.
template <class Job, class T, class Parse, class Format>
TextMember<Job> textListField(std::vector<T> Job::*member, Parse parse, Format format) {
    TextMember<Job> m;
    m.list = true;
    m.format = [member, format](const Job& job) {
        std::vector<std::string> text;
        for (const T& v : job.*member) text.push_back(format(v));
        return text;
    };
    m.parse = [member, parse](Job& job, std::span<const std::string> text) {
        std::vector<T> values;
        for (const std::string& t : text) {
            Result<T> value = parse(t);
            if (!value) return value.error().problem;
            values.push_back(std::move(*value));
        }
        job.*member = std::move(values);
        return std::string();
    };
    return m;
}

// The job as JSON, every field written (defaults too), paths relative to `baseDir` where it
// is not empty (so the file can move with its inputs).
template <class Job>
nlohmann::json jobToJson(const Job& job, JobFields<Job> fields,
                         const std::filesystem::path& baseDir = {});

// Sets the fields `json` names (an object) on `job`; paths resolve against `baseDir`. Keys in
// `ignored` are skipped (a manifest's "command"). Errors (usage, naming `source`): not an
// object, an unknown key (with the nearest known one), a value of the wrong type, a name
// outside the field's choices, text the field cannot parse.
template <class Job>
Status applyJobJson(Job& job, const nlohmann::json& json, JobFields<Job> fields,
                    const std::string& source, const std::filesystem::path& baseDir,
                    std::span<const std::string> ignored = {});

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
            [&](const auto& member) {
                using M = std::remove_cvref_t<decltype(member)>;
                if constexpr (std::is_same_v<M, TextMember<Job>>) {
                    const std::vector<std::string> text = member.format(job);
                    j[f.key] = member.list ? nlohmann::json(text) : nlohmann::json(text.front());
                } else {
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
                }
            },
            f.member);
    return j;
}

namespace detail {

// A text field's value from JSON: a string (a number too, as its text), or for lists one or
// a list of them; each checked against the choices and parsed.
template <class Job>
Status applyText(Job& job, const TextMember<Job>& member, const std::string& key,
                 const nlohmann::json& value, const std::string& source) {
    const nlohmann::json list =
        member.list && value.is_array() ? value : nlohmann::json::array({value});
    std::vector<std::string> text;
    for (const nlohmann::json& item : list) {
        if (item.is_string())
            text.push_back(item.template get<std::string>());
        else if (item.is_number() && member.choices.empty())
            text.push_back(item.dump());
        else
            return jobTypeError(key, member.list ? "a string or a list of strings" : "a string",
                                source);
        if (!member.choices.empty() && std::find(member.choices.begin(), member.choices.end(),
                                                 text.back()) == member.choices.end())
            return jobChoiceError(key, text.back(), member.choices, source);
    }
    if (std::string problem = member.parse(job, text); !problem.empty())
        return usageError(source, std::move(problem));
    return {};
}

} // namespace detail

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
        if (const auto* text = std::get_if<TextMember<Job>>(&field->member)) {
            if (Status s = detail::applyText(job, *text, key, value, source); !s) return s;
            continue;
        }
        Status applied = std::visit(
            [&](const auto& member) -> Status {
                using M = std::remove_cvref_t<decltype(member)>;
                if constexpr (std::is_same_v<M, TextMember<Job>>) {
                    return {}; // applied above
                } else {
                    using T = std::remove_cvref_t<decltype(job.*member)>;
                    if constexpr (std::is_same_v<T, std::string>) {
                        if (!value.is_string())
                            return detail::jobTypeError(key, "a string", source);
                        const std::string v = value.template get<std::string>();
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
                        if (!value.is_number())
                            return detail::jobTypeError(key, "a number", source);
                        job.*member = value.template get<T>();
                    }
                    return {};
                }
            },
            field->member);
        if (!applied) return applied;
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
