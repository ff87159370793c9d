#include <meso/io/isolation/module_loader.h>

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <vector>

namespace meso {

namespace {

std::filesystem::path executableDirectory() {
    char self[4096] = {};
    const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
    if (n <= 0) return {};
    return std::filesystem::path(std::string(self, size_t(n))).parent_path();
}

} // namespace

std::filesystem::path findModuleFile(const ModuleSpec& spec, std::string& tried) {
    std::vector<std::filesystem::path> candidates;
    if (const char* path = std::getenv(spec.environment); path && *path) {
        candidates.push_back(path); // an explicit choice: nothing else is tried
    } else {
        if (const auto dir = executableDirectory(); !dir.empty()) {
            candidates.push_back(dir / ".." / "lib" / "meso" / spec.file);
            // meso's reader process lives in lib/meso/ itself, beside the modules it loads.
            candidates.push_back(dir / spec.file);
        }
        if (spec.buildPath) candidates.push_back(spec.buildPath);
    }
    tried.clear();
    for (const auto& candidate : candidates) {
        std::error_code error;
        if (std::filesystem::exists(candidate, error)) return candidate;
        tried += (tried.empty() ? "" : ", ") + candidate.lexically_normal().string();
    }
    return {};
}

namespace {

LoadedModule load(const ModuleSpec& spec, int version) {
    const std::string what = spec.what;
    std::string tried;
    if (const std::filesystem::path candidate = findModuleFile(spec, tried); !candidate.empty()) {
        void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) return {nullptr, "cannot load the " + what + " module: " + dlerror()};
        using Entry = const void* (*)();
        const auto entry = reinterpret_cast<Entry>(dlsym(handle, spec.entry));
        const void* table = entry ? entry() : nullptr;
        if (!table || *static_cast<const int*>(table) != version)
            return {nullptr, "the " + what + " module " + candidate.string() +
                                 " belongs to another meso build"};
        return {table, {}};
    }
    return {nullptr, "this format needs meso's " + what + " module, " + spec.file +
                         ", which is not installed (looked in " + tried + ")"};
}

} // namespace

const LoadedModule& loadModule(const ModuleSpec& spec, int version) {
    static std::mutex mutex;
    static std::map<std::string, LoadedModule> loaded; // nodes never move: references stay
    const std::lock_guard<std::mutex> lock(mutex);
    const auto found = loaded.find(spec.file);
    if (found != loaded.end()) return found->second;
    return loaded.emplace(spec.file, load(spec, version)).first->second;
}

} // namespace meso
