#include <meso/jobs/batch.h>

#include <meso/core/atomic_file.h>
#include <meso/core/job_fields.h>
#include <meso/core/parallel.h>

#include <fmt/format.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <thread>

namespace meso {

namespace {

std::optional<int> parseCount(const std::string& text) {
    int value = 0;
    const char* end = text.data() + text.size();
    auto [p, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || p != end) return std::nullopt;
    return value;
}

const char* statusName(BatchStatus status) {
    switch (status) {
    case BatchStatus::kRan: return "ran";
    case BatchStatus::kSkipped: return "skipped";
    case BatchStatus::kFailed: return "failed";
    }
    return "failed";
}

nlohmann::json digests(const std::vector<std::string>& paths) {
    nlohmann::json j = nlohmann::json::object();
    for (const std::string& p : paths) {
        std::optional<std::string> d = fileDigest(p);
        j[p] = d ? nlohmann::json(*d) : nlohmann::json(nullptr);
    }
    return j;
}

Status makeOutputFolder(const std::string& output) {
    const std::filesystem::path folder = std::filesystem::path(output).parent_path();
    if (folder.empty()) return {};
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error)
        return outputError(folder.string(), "cannot make the output folder: " + error.message());
    return {};
}

// Runs one job: skips it when its sidecar matches, else runs it and writes the sidecar.
BatchJobReport runOne(const BatchJob& job, const BatchOptions& options) {
    BatchJobReport report;
    report.index = job.index;
    report.command = job.command;
    report.output = job.output;
    const auto start = std::chrono::steady_clock::now();
    const auto seconds = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    if (!options.force && sidecarMatches(job)) {
        report.status = BatchStatus::kSkipped;
        return report;
    }
    // A manifest of many assets writes out/<asset>/...: the job's folder is made here, since
    // every job writes beside its output path.
    if (Status made = makeOutputFolder(job.output); !made) {
        report.status = BatchStatus::kFailed;
        report.error = made.error().message();
        report.code = made.error().kind;
        return report;
    }
    // The digests the job reads, taken before it runs: the sidecar records what went in.
    const nlohmann::json inputs = digests(job.inputs);
    JobHooks hooks;
    hooks.warning = [&](const std::string& message) {
        if (options.warning) options.warning(job.output + ": " + message);
    };
    Result<JobResult> result = failure(ErrorKind::kFailure, job.output, "did not run");
    try {
        result = job.run(hooks);
    } catch (const std::exception& e) {
        result = failure(ErrorKind::kFailure, job.output, std::string("stopped: ") + e.what());
    }
    report.seconds = seconds();
    if (!result) {
        report.status = BatchStatus::kFailed;
        report.error = result.error().message();
        report.code = result.error().kind;
        return report;
    }
    nlohmann::json sidecar = {{"meso", MESO_VERSION},
                              {"command", job.command},
                              {"options", job.options},
                              {"inputs", inputs},
                              {"outputs", digests(result->outputs)},
                              {"seconds", report.seconds}};
    if (!result->details.is_null()) sidecar["result"] = result->details;
    if (Status s = detail::writeJsonFile(sidecarPath(job), sidecar); !s) {
        // A job is its files and its sidecar together: without the sidecar its files go too,
        // so a failed job never leaves outputs a rerun would take for finished work.
        for (const std::string& output : result->outputs) {
            std::error_code ignored;
            std::filesystem::remove(output, ignored);
        }
        report.status = BatchStatus::kFailed;
        report.error = s.error().message();
        report.code = s.error().kind;
        return report;
    }
    report.status = BatchStatus::kRan;
    return report;
}

} // namespace

Result<Shard> parseShard(const std::string& text) {
    const size_t slash = text.find('/');
    if (slash != std::string::npos) {
        std::optional<int> index = parseCount(text.substr(0, slash));
        std::optional<int> count = parseCount(text.substr(slash + 1));
        if (index && count && *count > 0 && *index >= 0 && *index < *count)
            return Shard{*index, *count};
    }
    return usageError("--shard takes I/N with 0 <= I < N, not '" + text + "'");
}

Result<Shard> shardFromEnvironment(const std::function<const char*(const char*)>& getenv,
                                   int shards) {
    if (const char* id = getenv("SLURM_ARRAY_TASK_ID")) {
        const char* count = getenv("SLURM_ARRAY_TASK_COUNT");
        const char* min = getenv("SLURM_ARRAY_TASK_MIN");
        std::optional<int> i = parseCount(id);
        std::optional<int> n = count ? parseCount(count) : std::optional<int>(shards);
        std::optional<int> first = min ? parseCount(min) : std::optional<int>(0);
        if (!i || !n || !first || *n <= 0 || *i - *first < 0 || *i - *first >= *n)
            return usageError(fmt::format(
                "SLURM_ARRAY_TASK_ID {} does not name one of SLURM_ARRAY_TASK_COUNT {} shards "
                "from SLURM_ARRAY_TASK_MIN {}",
                id, count ? count : "(unset)", min ? min : "(unset)"));
        return Shard{*i - *first, *n};
    }
    if (const char* index = getenv("JOB_COMPLETION_INDEX")) {
        std::optional<int> i = parseCount(index);
        if (shards <= 0)
            return usageError("JOB_COMPLETION_INDEX is set: give the job's completions as "
                              "--shards N");
        if (!i || *i < 0 || *i >= shards)
            return usageError(
                fmt::format("JOB_COMPLETION_INDEX {} is not below --shards {}", index, shards));
        return Shard{*i, shards};
    }
    return Shard{0, shards > 0 ? shards : 1};
}

bool inShard(size_t jobIndex, Shard shard) {
    return jobIndex % size_t(shard.count) == size_t(shard.index);
}

std::optional<std::string> fileDigest(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    uint64_t hash = 14695981039346656037ull;
    char buffer[1 << 16];
    while (in) {
        in.read(buffer, sizeof buffer);
        for (std::streamsize i = 0; i < in.gcount(); ++i)
            hash = (hash ^ uint8_t(buffer[i])) * 1099511628211ull;
    }
    return fmt::format("{:016x}", hash);
}

std::string sidecarPath(const BatchJob& job) { return job.output + ".meso.json"; }

bool sidecarMatches(const BatchJob& job) {
    Result<nlohmann::json> sidecar = detail::readJsonFile(sidecarPath(job));
    if (!sidecar || !sidecar->is_object()) return false;
    const nlohmann::json& s = *sidecar;
    if (s.value("meso", "") != MESO_VERSION || s.value("command", "") != job.command ||
        !s.contains("options") || s["options"] != job.options || !s.contains("inputs") ||
        s["inputs"] != digests(job.inputs) || !s.contains("outputs") || !s["outputs"].is_object() ||
        s["outputs"].empty())
        return false;
    // Every output still holds what the job wrote.
    for (const auto& [path, digest] : s["outputs"].items())
        if (!digest.is_string() || fileDigest(path) != digest.get<std::string>()) return false;
    return true;
}

std::vector<BatchJobReport> runBatch(const std::vector<BatchJob>& jobs,
                                     const BatchOptions& options) {
    std::vector<const BatchJob*> mine;
    for (const BatchJob& job : jobs)
        if (inShard(job.index, options.shard)) mine.push_back(&job);
    std::vector<BatchJobReport> reports(mine.size());
    const int workers = std::max(1, std::min(options.parallelJobs, int(mine.size())));
    // Each worker runs its jobs in an arena of its share of the threads; the jobs' results do
    // not depend on the thread count (core/parallel.h), so the split changes no byte.
    const int threadsEach = std::max(1, activeThreadCount() / workers);
    std::atomic<size_t> next{0};
    std::mutex finishedMutex;
    auto work = [&] {
        tbb::task_arena arena(threadsEach);
        for (size_t i = next++; i < mine.size(); i = next++) {
            arena.execute([&] { reports[i] = runOne(*mine[i], options); });
            if (options.finished) {
                std::lock_guard lock(finishedMutex);
                options.finished(reports[i]);
            }
        }
    };
    std::vector<std::thread> threads;
    for (int w = 1; w < workers; ++w) threads.emplace_back(work);
    work();
    for (std::thread& t : threads) t.join();
    return reports;
}

nlohmann::json batchReportJson(const std::vector<BatchJobReport>& reports,
                               const std::string& manifest, Shard shard) {
    nlohmann::json jobs = nlohmann::json::array();
    for (const BatchJobReport& r : reports)
        jobs.push_back({{"index", r.index},
                        {"command", r.command},
                        {"output", r.output},
                        {"status", statusName(r.status)},
                        {"seconds", r.seconds},
                        {"error", r.error},
                        {"exit", int(r.code)}});
    return {{"meso", MESO_VERSION},
            {"manifest", manifest},
            {"shard", shard.index},
            {"shards", shard.count},
            {"jobs", jobs}};
}

std::string batchReportPath(const std::string& dir, Shard shard) {
    return (std::filesystem::path(dir) /
            fmt::format("batch-report-{}-of-{}.json", shard.index, shard.count))
        .string();
}

Result<MergedBatchReport> mergeBatchReports(const std::string& dir) {
    std::error_code ec;
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.starts_with("batch-report-") && name.ends_with(".json"))
            files.push_back(entry.path().string());
    }
    if (ec) return inputError(dir, "cannot list the folder");
    if (files.empty()) return inputError(dir, "holds no batch-report-*.json");
    std::sort(files.begin(), files.end());
    nlohmann::json jobs = nlohmann::json::array();
    std::set<int> seen;
    int shards = 0;
    for (const std::string& file : files) {
        Result<nlohmann::json> report = detail::readJsonFile(file);
        if (!report) return report.error();
        if (!report->is_object() || !(*report)["jobs"].is_array() ||
            !(*report)["shard"].is_number_integer() || !(*report)["shards"].is_number_integer())
            return inputError(file, "is not a meso batch report");
        seen.insert((*report)["shard"].get<int>());
        shards = std::max(shards, (*report)["shards"].get<int>());
        for (const nlohmann::json& job : (*report)["jobs"]) jobs.push_back(job);
    }
    // Failures first, then manifest order.
    std::stable_sort(jobs.begin(), jobs.end(),
                     [](const nlohmann::json& a, const nlohmann::json& b) {
                         const bool af = a.value("status", "") == "failed",
                                    bf = b.value("status", "") == "failed";
                         if (af != bf) return af;
                         return a.value("index", 0) < b.value("index", 0);
                     });
    MergedBatchReport merged;
    int ran = 0, skipped = 0;
    for (const nlohmann::json& job : jobs) {
        const std::string status = job.value("status", "");
        merged.failed += status == "failed";
        ran += status == "ran";
        skipped += status == "skipped";
    }
    for (int i = 0; i < shards; ++i)
        if (!seen.count(i)) merged.missingShards.push_back(fmt::format("{}/{}", i, shards));
    merged.summary = {{"failed", merged.failed},
                      {"ran", ran},
                      {"skipped", skipped},
                      {"missing_shards", merged.missingShards},
                      {"jobs", jobs}};
    return merged;
}

} // namespace meso
