#include <meso/io/oiio_backend.h>

#include <dlfcn.h>
#include <unistd.h>

#include <filesystem>
#include <mutex>

namespace meso {

namespace {

std::filesystem::path executableDirectory() {
    char self[4096] = {};
    const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
    if (n <= 0) return {};
    return std::filesystem::path(std::string(self, size_t(n))).parent_path();
}

struct Loaded {
    const OiioBackend* backend = nullptr;
    std::string problem;
};

Loaded load() {
    std::vector<std::filesystem::path> candidates;
    if (const char* path = std::getenv("MESO_OIIO_MODULE"); path && *path) {
        candidates.push_back(path); // an explicit choice: nothing else is tried
    } else {
        if (const auto dir = executableDirectory(); !dir.empty())
            candidates.push_back(dir / ".." / "lib" / "meso" / "meso_oiio.so");
#ifdef MESO_OIIO_MODULE_BUILD_PATH
        candidates.push_back(MESO_OIIO_MODULE_BUILD_PATH);
#endif
    }
    std::string tried;
    for (const auto& candidate : candidates) {
        std::error_code error;
        if (!std::filesystem::exists(candidate, error)) {
            tried += (tried.empty() ? "" : ", ") + candidate.lexically_normal().string();
            continue;
        }
        void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle)
            return {nullptr, std::string("cannot load the OpenImageIO module: ") + dlerror()};
        using Entry = const OiioBackend* (*)();
        const auto entry = reinterpret_cast<Entry>(dlsym(handle, "meso_oiio_backend"));
        const OiioBackend* backend = entry ? entry() : nullptr;
        if (!backend || backend->version != kOiioBackendVersion)
            return {nullptr, "the OpenImageIO module " + candidate.string() +
                                 " belongs to another meso build"};
        return {backend, {}};
    }
    return {nullptr, "this format needs meso's OpenImageIO module, meso_oiio.so, which is not "
                     "installed (looked in " +
                         tried + ")"};
}

} // namespace

Result<const OiioBackend*> oiioBackend(const std::string& pathForErrors) {
    static std::once_flag once;
    static Loaded loaded;
    std::call_once(once, [] { loaded = load(); });
    if (!loaded.backend) return Error{pathForErrors, {}, loaded.problem, ExitCode::kMissingFeature};
    return loaded.backend;
}

} // namespace meso
