#include <meso_support/core/command_timing.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sys/resource.h>
#include <unistd.h>
#include <vector>

namespace meso {

namespace {

double seconds(const rusage& r) {
    return double(r.ru_utime.tv_sec + r.ru_stime.tv_sec) +
           1e-6 * double(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

} // namespace

RunTime timeCommand(const std::string& command) {
    rusage before{}, after{};
    getrusage(RUSAGE_CHILDREN, &before);
    const auto a = std::chrono::steady_clock::now();
    const int status = std::system((command + " >/dev/null 2>&1").c_str());
    const auto b = std::chrono::steady_clock::now();
    getrusage(RUSAGE_CHILDREN, &after);
    if (status != 0) std::fprintf(stderr, "command failed (%d): %s\n", status, command.c_str());
    return {std::chrono::duration<double>(b - a).count(), seconds(after) - seconds(before)};
}

RunTime medianRun(const std::string& command, int repeats) {
    std::vector<double> wall, cpu;
    for (int i = 0; i < std::max(repeats, 1); ++i) {
        const RunTime t = timeCommand(command);
        wall.push_back(t.wall), cpu.push_back(t.cpu);
    }
    std::sort(wall.begin(), wall.end());
    std::sort(cpu.begin(), cpu.end());
    return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

double processCpuSeconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return seconds(usage);
}

std::string programBesideThisOne(const std::string& name) {
    char self[4096] = {};
    const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
    const std::filesystem::path bin =
        std::filesystem::path(std::string(self, size_t(std::max<ssize_t>(n, 0)))).parent_path();
    return (bin / name).string();
}

bool haveCommand(const std::string& name) {
    return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

} // namespace meso
