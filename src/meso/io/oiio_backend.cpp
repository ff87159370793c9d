#include <meso/io/oiio_backend.h>

#include <meso/io/exr_header.h>
#include <meso/io/module_loader.h>

// Defined where a program links the module's source itself (the fuzz targets): then no module
// is loaded. The module proper keeps its copy to itself (RTLD_LOCAL), so this stays null in meso.
extern "C" const meso::OiioBackend* meso_oiio_backend() __attribute__((weak));

namespace meso {

Result<const OiioBackend*> oiioBackend(const std::string& pathForErrors) {
    if (meso_oiio_backend) return meso_oiio_backend();
#ifdef MESO_OIIO_MODULE_BUILD_PATH
    const char* buildPath = MESO_OIIO_MODULE_BUILD_PATH;
#else
    const char* buildPath = nullptr;
#endif
    const LoadedModule& loaded = loadModule(
        {"meso_oiio.so", "meso_oiio_backend", "MESO_OIIO_MODULE", buildPath, "OpenImageIO"},
        kOiioBackendVersion);
    if (!loaded.table) return Error{pathForErrors, {}, loaded.problem, ExitCode::kMissingFeature};
    return static_cast<const OiioBackend*>(loaded.table);
}

Result<const OiioBackend*> oiioBackendToRead(const std::string& path) {
    MESO_TRY(checkExrHeaderFile(path));
    return oiioBackend(path);
}

} // namespace meso
