// A batch manifest: {"jobs": [{"command": "height2normal", "input": "a.png", "output": ...}]},
// each job naming a subcommand (bake, convert, height2normal, normal2height, mips, tangents)
// and that subcommand's options under its long flags' keys ("input" for the positional
// argument). Relative paths resolve against the manifest's folder. A manifest is checked whole
// before anything runs, so a typo stops the batch instead of one job.
#pragma once

#include <meso/core/result.h>
#include <meso/jobs/job.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace meso {

struct BatchJob {
    size_t index = 0; // place in the manifest, from 0
    std::string command;
    nlohmann::json options;          // every field of the job, paths absolute
    std::vector<std::string> inputs; // the files the job reads
    std::string output;              // the first output; its sidecar is output + ".meso.json"
    // Runs the job and returns every file it wrote.
    std::function<Result<JobResult>(const JobHooks&)> run;
};

// The commands a manifest may name.
std::vector<std::string> batchCommands();

// One manifest job from its JSON; `source` names it in errors ("m.json (job 3)").
Result<BatchJob> parseBatchJob(const nlohmann::json& json, const std::string& source,
                               const std::string& baseDir);

// Errors: input (unreadable, not JSON), usage (no "jobs" list, an unknown command or option,
// a bad value, two jobs writing the same first output), each naming the manifest and the job.
Result<std::vector<BatchJob>> readBatchManifest(const std::string& path);

} // namespace meso
