// Bake-job files (meso bake --job, a batch manifest's bake entries): JSON text onto a BakeJob
// through the job's field table, then its checks and its listed groups, as `meso bake` reads it.
#include <meso/jobs/bake_job.h>

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const nlohmann::json json = nlohmann::json::parse(data, data + size, nullptr, false);
    if (json.is_discarded()) return 0;
    meso::BakeJob job;
    if (!meso::applyJobJson(job, json, meso::bakeJobFields(), "/fuzz/job.json", "/fuzz")) return 0;
    (void)meso::validateBakeJob(job, "/fuzz/job.json");
    (void)meso::bakeGroupSpecs(job, "/fuzz/job.json");
    for (meso::BakeMap map : meso::bakeJobMaps(job)) (void)meso::bakeOutputPath(job, map, 1001);
    return 0;
}
