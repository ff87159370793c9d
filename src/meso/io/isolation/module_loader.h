// meso's optional modules: shared objects built from this tree that carry a big dependency
// (OpenImageIO, Assimp) and are loaded the first time a file needs it, so that a run which
// never does never pays for loading that dependency's libraries. Each exports one C function
// returning a table whose first member is its version.
#pragma once

#include <filesystem>
#include <string>

namespace meso {

struct ModuleSpec {
    const char* file;        // "meso_oiio.so": found in lib/meso/ beside bin/
    const char* entry;       // the exported function returning the table
    const char* environment; // a variable that names the module's full path instead
    const char* buildPath;   // the build tree's copy, for programs outside bin/ (or null)
    const char* what;        // "OpenImageIO", for messages
};

struct LoadedModule {
    const void* table = nullptr; // the entry's result; null when `problem` says why
    std::string problem;
};

// Where the module's file is: $environment alone where it is set; otherwise ../lib/meso/<file>
// beside the running executable, then <file> in the executable's own folder (for programs that
// live in lib/meso/), then buildPath. Empty, with `tried` listing the places looked
// in, if none exists. (Also finds meso's helper programs, which sit beside the modules.)
std::filesystem::path findModuleFile(const ModuleSpec& spec, std::string& tried);

// Loads the module and calls its entry, once per module file for the process (later calls
// return the first result). `version` must match the table's first int.
const LoadedModule& loadModule(const ModuleSpec& spec, int version);

} // namespace meso
