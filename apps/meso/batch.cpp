// meso batch MANIFEST.json [--shard I/N] [--jobs K]: a manifest's jobs as one shard of N, and
// meso batch --report DIR: the shards' reports merged (the runner is jobs/batch.h).
#include "command.h"

#include <meso/core/job_fields.h>
#include <meso/jobs/batch.h>

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

namespace meso::cli {

namespace {

struct BatchArgs {
    std::string manifest, shard, reportDir, merge;
    int shards = 0, jobs = 1;
    bool force = false, json = false;
};

void printJobLine(const std::string& status, double seconds, const std::string& command,
                  const std::string& output, const std::string& error) {
    std::printf("%-8s %7.2f s  %-13s %s%s\n", status.c_str(), seconds, command.c_str(),
                output.c_str(), error.empty() ? "" : ("  " + error).c_str());
    std::fflush(stdout);
}

int mergeReports(const BatchArgs& args) {
    Result<MergedBatchReport> merged = mergeBatchReports(args.merge);
    if (!merged) return reportError(merged.error());
    if (args.json) {
        std::printf("%s\n", merged->summary.dump(2).c_str());
    } else {
        for (const nlohmann::json& job : merged->summary["jobs"])
            printJobLine(job.value("status", ""), job.value("seconds", 0.0),
                         job.value("command", ""), job.value("output", ""), job.value("error", ""));
        std::printf("%d ran, %d skipped, %d failed\n", merged->summary["ran"].get<int>(),
                    merged->summary["skipped"].get<int>(), merged->failed);
    }
    for (const std::string& shard : merged->missingShards)
        std::fprintf(stderr, "error: shard %s has no report in '%s'\n", shard.c_str(),
                     args.merge.c_str());
    return merged->failed > 0 || !merged->missingShards.empty() ? int(ErrorKind::kFailure) : 0;
}

int runManifest(const BatchArgs& args) {
    if (args.manifest.empty()) return reportError(usageError("batch needs a MANIFEST.json"));
    if (args.jobs < 1) return reportError(usageError("--jobs must be at least 1"));
    Result<Shard> shard =
        args.shard.empty()
            ? shardFromEnvironment([](const char* n) { return std::getenv(n); }, args.shards)
            : parseShard(args.shard);
    if (!shard) return reportError(shard.error());
    Result<std::vector<BatchJob>> jobs = readBatchManifest(args.manifest);
    if (!jobs) return reportError(jobs.error());
    const std::string reportDir =
        !args.reportDir.empty() ? args.reportDir
                                : std::filesystem::absolute(args.manifest).parent_path().string();
    BatchOptions options;
    options.shard = *shard;
    options.parallelJobs = args.jobs;
    options.force = args.force;
    options.warning = warn;
    options.finished = [](const BatchJobReport& r) {
        const char* status = r.status == BatchStatus::kRan       ? "ran"
                             : r.status == BatchStatus::kSkipped ? "skipped"
                                                                 : "failed";
        printJobLine(status, r.seconds, r.command, r.output, r.error);
    };
    const std::vector<BatchJobReport> reports = runBatch(*jobs, options);
    const std::string reportPath = batchReportPath(reportDir, *shard);
    if (Status s =
            detail::writeJsonFile(reportPath, batchReportJson(reports, args.manifest, *shard));
        !s)
        return reportError(s.error());
    int failed = 0;
    for (const BatchJobReport& r : reports) failed += r.status == BatchStatus::kFailed;
    std::printf("shard %d/%d: %zu jobs, %d failed; report: %s\n", shard->index, shard->count,
                reports.size(), failed, reportPath.c_str());
    return failed > 0 ? int(ErrorKind::kFailure) : 0;
}

} // namespace

RunCommand addBatchCommand(CLI::App& parent, const GlobalOptions&) {
    CLI::App* sub = parent.add_subcommand(
        "batch", "run a manifest's jobs as one shard of N, or merge the shards' reports");
    auto args = std::make_shared<BatchArgs>();
    sub->add_option("manifest", args->manifest,
                    "manifest: {\"jobs\": [{\"command\": ..., options by long flag}]}");
    sub->add_option("--shard", args->shard,
                    "run shard I of N (I/N, from 0): the jobs with index % N == I "
                    "(default: SLURM_ARRAY_TASK_ID / JOB_COMPLETION_INDEX, else all)");
    sub->add_option("--shards", args->shards,
                    "shard count where the engine gives only an index (JOB_COMPLETION_INDEX)");
    sub->add_option("--jobs", args->jobs, "jobs run at once, the threads split between them")
        ->capture_default_str();
    sub->add_flag("--force", args->force, "rerun jobs whose sidecar says they are done");
    sub->add_option("--report-dir", args->reportDir,
                    "folder of this shard's batch-report-I-of-N.json (default: the manifest's)");
    sub->add_option("--report", args->merge,
                    "merge the batch-report-*.json in this folder, failures first");
    sub->add_flag("--json", args->json, "with --report: print the merged report as JSON");
    return [args] { return args->merge.empty() ? runManifest(*args) : mergeReports(*args); };
}

} // namespace meso::cli
