// Every command meso runs as a job, by name: {name, summary, fields, validate, run}. Batch
// manifests and Python's run_job find a job here; the command line's subcommands take their
// names and one-line summaries from it and their flags from the same field tables, so the three
// front ends cannot drift apart. Options arrive as JSON under the long flags' keys and become
// the job's typed struct at this edge (core/job_fields.h); the run sees only typed options.
#pragma once

#include <meso/core/result.h>
#include <meso/jobs/batch_manifest.h>

#include <nlohmann/json.hpp>

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace meso {

struct JobKind {
    const char* name;    // the subcommand and a manifest's "command"
    const char* summary; // one line for --help
    // The JSON keys it takes (its long flags), with their help lines.
    std::vector<std::pair<std::string, std::string>> fields;
    // Parses `json` into the typed job (relative paths against `baseDir`), checks its values
    // without touching a file (usage errors naming `source`) and returns it ready to run.
    std::function<Result<BatchJob>(const nlohmann::json& json, const std::string& source,
                                   const std::string& baseDir)>
        prepare;
};

// Every job, in the order `meso --help` lists them.
std::span<const JobKind> jobRegistry();
// The job named `name`, or null.
const JobKind* findJobKind(std::string_view name);
// Its one-line summary ("" for a name that is not a job).
const char* jobSummary(std::string_view name);

} // namespace meso
