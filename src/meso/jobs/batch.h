// Running a manifest's jobs (jobs/batch_manifest.h) as one of N shards that never talk to each
// other: shard I of N runs the jobs whose manifest index k has k % N == I (round-robin in
// manifest order), so any job-array engine that starts N copies with their index splits the
// work exactly once. Each finished job leaves a sidecar, OUTPUT.meso.json (meso's version, the
// options, the digests of its inputs and outputs, the seconds), so a rerun skips what is done;
// one failing job never stops the others; each shard's run ends in a JSON report.
#pragma once

#include <meso/core/result.h>
#include <meso/jobs/batch_manifest.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace meso {

struct Shard {
    int index = 0, count = 1;
};

// "I/N" with 0 <= I < N. Usage error otherwise.
Result<Shard> parseShard(const std::string& text);

// The shard an engine's environment names: SLURM_ARRAY_TASK_ID (minus SLURM_ARRAY_TASK_MIN)
// of SLURM_ARRAY_TASK_COUNT, else Kubernetes' JOB_COMPLETION_INDEX of `shards`, else 0 of 1.
// `getenv` is the lookup (std::getenv in the CLI, a map in tests).
Result<Shard> shardFromEnvironment(const std::function<const char*(const char*)>& getenv,
                                   int shards = 0);

bool inShard(size_t jobIndex, Shard shard);

// 64-bit FNV-1a of a file's bytes as 16 hex digits; nullopt when it cannot be read.
std::optional<std::string> fileDigest(const std::string& path);

std::string sidecarPath(const BatchJob& job);
// Whether the job's sidecar records this meso, these options and the digests its inputs and
// outputs have now (a job to skip).
bool sidecarMatches(const BatchJob& job);

enum class BatchStatus { kRan, kSkipped, kFailed };

struct BatchJobReport {
    size_t index = 0;
    std::string command, output;
    BatchStatus status = BatchStatus::kFailed;
    double seconds = 0;
    std::string error; // the error line of a failed job
    ErrorKind code = ErrorKind::kOk;
};

struct BatchOptions {
    Shard shard;
    int parallelJobs = 1; // jobs at once; the threads are split between them
    bool force = false;   // rerun jobs whose sidecar matches
    std::function<void(const std::string&)> warning;
    std::function<void(const BatchJobReport&)> finished; // after each job; calls never overlap
};

// Runs the shard's jobs; the reports are in manifest order.
std::vector<BatchJobReport> runBatch(const std::vector<BatchJob>& jobs,
                                     const BatchOptions& options);

// A shard's report: {"meso", "manifest", "shard", "shards", "jobs": [{"index", "command",
// "output", "status": "ran" | "skipped" | "failed", "seconds", "error", "exit"}]}.
nlohmann::json batchReportJson(const std::vector<BatchJobReport>& reports,
                               const std::string& manifest, Shard shard);
// The file a shard's report goes to in `dir`: batch-report-I-of-N.json.
std::string batchReportPath(const std::string& dir, Shard shard);

struct MergedBatchReport {
    nlohmann::json summary; // {"jobs": failures first, then manifest order; "failed", ...}
    std::vector<std::string> missingShards; // "2/4" for each shard without a report
    int failed = 0;
};

// Merges every batch-report-*.json in `dir`. Input error when there is none or one is broken.
Result<MergedBatchReport> mergeBatchReports(const std::string& dir);

} // namespace meso
