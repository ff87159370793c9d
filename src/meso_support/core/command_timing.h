// Timing whole commands side by side, as the benchmarks that race another tool do (nvcompress
// against `meso convert`): wall and CPU seconds of a child process, medians of several runs, and
// where the programs are.
#pragma once

#include <string>

namespace meso {

// Wall seconds and CPU seconds (user + system, of the child and its threads) of one run. On a
// shared machine the CPU time is the steadier figure.
struct RunTime {
    double wall = 0, cpu = 0;
};

// Runs `command` through the shell with its output discarded; a failure is reported on stderr
// (the time is still returned).
RunTime timeCommand(const std::string& command);

// The medians of wall and of CPU time over `repeats` (at least 1) runs, each taken on its own.
RunTime medianRun(const std::string& command, int repeats);

// CPU seconds of this process so far (user + system, every thread).
double processCpuSeconds();

// The path of `name` in the directory of the running executable (build/bin/meso beside
// build/bin/bench_*).
std::string programBesideThisOne(const std::string& name);

// Whether `name` is a command on PATH.
bool haveCommand(const std::string& name);

} // namespace meso
