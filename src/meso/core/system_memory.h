// What the machine lets this process use, and what it has used: for stating a job's memory
// before it is needed (jobs/bake_memory.h) and for reporting its peak.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace meso {

struct MemoryLimit {
    uint64_t bytes = 0;
    std::string source; // "MemAvailable", "cgroup memory.max" or "--memory-limit"
};

// The memory a new allocation may take now: /proc/meminfo's MemAvailable, or less where this
// process's cgroup (v2: memory.max − memory.current; v1: memory.limit_in_bytes −
// memory.usage_in_bytes) allows less. Empty where neither can be read.
std::optional<MemoryLimit> availableMemory();

// Peak resident memory of this process so far (VmHWM in /proc/self/status, else getrusage's
// ru_maxrss), in bytes.
uint64_t peakResidentBytes();

// "12G", "512M", "64k", "1.5G" or plain bytes (binary units: k = 1024). Empty on a malformed
// value or zero.
std::optional<uint64_t> parseByteSize(std::string_view text);
// 1536 MiB → "1.5 GB", 800 MiB → "800 MB" (binary units, as parseByteSize reads them).
std::string formatByteSize(uint64_t bytes);

} // namespace meso
