// What every file-to-file job of meso shares (height2normal, normal2height, convert, mips,
// tangents; the bake's own API is jobs/bake_job.h): hooks for warnings, and a result naming the
// files written and the line the command line prints. Each job's options are a struct with a
// field table (core/job_fields.h) whose keys are the subcommand's long flags, so the command
// line, batch manifests and the Python module run the same call.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace meso {

struct JobHooks {
    std::function<void(const std::string&)> warning; // one line each; may be empty

    void warn(const std::string& message) const {
        if (warning) warning(message);
    }
};

struct JobResult {
    std::vector<std::string> outputs; // every file written
    std::string report;               // what the command prints on success (may be empty)
    // What the job chose or found that its options do not say (a bake's measured reach, its
    // misses); batch sidecars record it under "result". Null: nothing.
    nlohmann::json details = nullptr;
};

} // namespace meso
