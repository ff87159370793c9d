// A subcommand's options from its job's field table (core/job_fields.h): one flag per field,
// `--job FILE` to start from a saved job (flags given as well override it) and `--save-job
// FILE` to write the job that runs. The flags and the JSON keys are the same table, so they
// cannot drift apart.
#pragma once

#include "command.h"

#include <meso/core/job_fields.h>
#include <meso/jobs/job.h>

#include <cstdio>

#include <map>
#include <memory>
#include <string>
#include <variant>

namespace meso::cli {

template <class Job>
class JobOptions {
public:
    // Adds the fields' flags and --job / --save-job to `sub`.
    JobOptions(CLI::App& sub, JobFields<Job> fields) : mFields(fields) {
        for (const JobField<Job>& f : fields) {
            std::string name = f.positional ? std::string(f.key) : "--" + std::string(f.key);
            if (f.shortFlag) name = std::string(f.shortFlag) + "," + name;
            CLI::Option* option = std::visit(
                [&](const auto& member) -> CLI::Option* {
                    using M = std::remove_cvref_t<decltype(member)>;
                    if constexpr (std::is_same_v<M, TextMember<Job>>)
                        return addText(sub, name, f, member);
                    else {
                        using T = std::remove_cvref_t<decltype(mFlags.*member)>;
                        if constexpr (std::is_same_v<T, bool>)
                            return sub.add_flag(name, mFlags.*member, f.help);
                        else if constexpr (std::is_same_v<T, nlohmann::json>)
                            return sub.add_option(name, mJsonTexts[f.key], f.help);
                        else
                            return sub.add_option(name, mFlags.*member, f.help)
                                ->capture_default_str();
                    }
                },
                f.member);
            mOptions[f.key] = option;
        }
        sub.add_option("--job", mJobFile,
                       "start from this saved job (JSON; flags given as well "
                       "override it)");
        sub.add_option("--save-job", mSaveFile,
                       "write the job that runs as JSON (paths relative to that file)");
    }

    // The job: the --job file's (else the defaults), with every flag given on the command line
    // applied over it; written to --save-job if given.
    Result<Job> job() const {
        Job job;
        if (!mJobFile.empty())
            if (Status s = readJobFile(job, mJobFile, mFields); !s) return s.error();
        for (const JobField<Job>& f : mFields) {
            if (mOptions.at(f.key)->count() == 0) continue;
            if (const auto* text = std::get_if<TextMember<Job>>(&f.member)) {
                // Parsed and checked as a job file's value is (its message names the flag).
                const std::vector<std::string>& given = mTexts.at(f.key);
                const nlohmann::json value =
                    text->list ? nlohmann::json(given) : nlohmann::json(given.front());
                nlohmann::json object = {{f.key, value}};
                if (Status s = applyJobJson(job, object, mFields, {}, {}); !s) return s.error();
                continue;
            }
            if (auto* json = std::get_if<nlohmann::json Job::*>(&f.member)) {
                // A JSON file, or the JSON itself.
                Result<nlohmann::json> value = parseJsonArgument(mJsonTexts.at(f.key), f.key);
                if (!value) return value.error();
                nlohmann::json object = {{f.key, *value}};
                if (Status s = applyJobJson(job, object, mFields, "--" + std::string(f.key), {});
                    !s)
                    return s.error();
                continue;
            }
            std::visit(
                [&](const auto& member) {
                    using M = std::remove_cvref_t<decltype(member)>;
                    if constexpr (!std::is_same_v<M, TextMember<Job>>) {
                        using T = std::remove_cvref_t<decltype(job.*member)>;
                        if constexpr (!std::is_same_v<T, nlohmann::json>)
                            job.*member = mFlags.*member;
                    }
                },
                f.member);
        }
        if (!mSaveFile.empty())
            if (Status s = writeJobFile(job, mSaveFile, mFields); !s) return s.error();
        return job;
    }

    // The --save-job file; empty when not given.
    const std::string& saveFile() const { return mSaveFile; }

private:
    JobFields<Job> mFields;
    Job mFlags; // the values the flags parse into
    std::map<std::string, CLI::Option*> mOptions;
    std::map<std::string, std::string> mJsonTexts;          // structured options as given
    std::map<std::string, std::vector<std::string>> mTexts; // typed options as given

    // A typed option's flag: its text, checked against its names where it has them, with the
    // default job's value as the default --help shows.
    CLI::Option* addText(CLI::App& sub, const std::string& name, const JobField<Job>& f,
                         const TextMember<Job>& text) {
        std::vector<std::string>& given = mTexts[f.key];
        std::string shown;
        for (const std::string& s : text.format(Job{})) shown += (shown.empty() ? "" : " ") + s;
        CLI::Option* option = nullptr;
        if (text.list) {
            option = sub.add_option(name, given, f.help);
            if (!text.choices.empty()) option->check(choiceValidator(text.choices));
        } else {
            given.resize(1);
            option = text.choices.empty()
                         ? sub.add_option(name, given.front(), f.help)
                         : addChoice(sub, name, given.front(), text.choices, f.help);
        }
        return option->default_str(shown);
    }
    std::string mJobFile, mSaveFile;

    static Result<nlohmann::json> parseJsonArgument(const std::string& text,
                                                    const std::string& key) {
        const size_t first = text.find_first_not_of(" \t\n");
        if (first != std::string::npos && (text[first] == '[' || text[first] == '{')) {
            nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
            if (j.is_discarded())
                return usageError("--" + key + " is neither a JSON file nor valid JSON text");
            return j;
        }
        return detail::readJsonFile(text);
    }
};

// A subcommand that adds `fields` as flags and runs `run(job, hooks)` (a jobs/ call): reports
// its error, or prints its report.
template <class Job, class Run>
RunCommand addJobCommand(CLI::App& sub, JobFields<Job> fields, Run run) {
    auto options = std::make_shared<JobOptions<Job>>(sub, fields);
    return [options, run] {
        Result<Job> job = options->job();
        if (!job) return reportError(job.error());
        Result<JobResult> result = run(*job, JobHooks{warn});
        if (!result) return reportError(result.error());
        if (!result->report.empty()) std::printf("%s\n", result->report.c_str());
        return 0;
    };
}

} // namespace meso::cli
