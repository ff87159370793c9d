#include <meso/jobs/batch_manifest.h>

#include <meso/core/job_fields.h>
#include <meso/jobs/job_registry.h>

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <set>

namespace meso {

std::vector<std::string> batchCommands() {
    std::vector<std::string> names;
    for (const JobKind& kind : jobRegistry()) names.push_back(kind.name);
    std::sort(names.begin(), names.end());
    return names;
}

Result<BatchJob> parseBatchJob(const nlohmann::json& json, const std::string& source,
                               const std::string& baseDir) {
    if (!json.is_object() || !json.contains("command") || !json["command"].is_string())
        return usageError(source, "a job is an object with a \"command\" string");
    const std::string command = json["command"].get<std::string>();
    if (const JobKind* kind = findJobKind(command)) return kind->prepare(json, source, baseDir);
    std::string list;
    for (const std::string& c : batchCommands()) list += (list.empty() ? "" : ", ") + c;
    return usageError(source, fmt::format("unknown command '{}' (one of {})", command, list));
}

Result<std::vector<BatchJob>> readBatchManifest(const std::string& path) {
    Result<nlohmann::json> json = detail::readJsonFile(path);
    if (!json) return json.error();
    if (!json->is_object() || !json->contains("jobs") || !(*json)["jobs"].is_array())
        return usageError(path, "a manifest is an object with a \"jobs\" list");
    const std::string baseDir =
        std::filesystem::absolute(std::filesystem::path(path)).parent_path().string();
    std::vector<BatchJob> jobs;
    std::set<std::string> outputs;
    for (const nlohmann::json& entry : (*json)["jobs"]) {
        const std::string source = fmt::format("{} (job {})", path, jobs.size() + 1);
        Result<BatchJob> job = parseBatchJob(entry, source, baseDir);
        if (!job) return job.error();
        const std::string output =
            std::filesystem::weakly_canonical(std::filesystem::path(job->output)).string();
        if (!outputs.insert(output).second)
            return usageError(source, "another job writes \"" + job->output + "\" too");
        job->index = jobs.size();
        jobs.push_back(std::move(*job));
    }
    return jobs;
}

} // namespace meso
