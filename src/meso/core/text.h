// Small string helpers shared by readers, writers and the command line.
#pragma once

#include <cstddef>
#include <string>

namespace meso {

// The path's extension in lower case, with its dot (".png"); empty if it has none.
std::string lowerExtension(const std::string& path);

// Levenshtein distance: the fewest single-character insertions, deletions and substitutions
// that turn a into b. Used to suggest the nearest valid name for a typo.
size_t editDistance(const std::string& a, const std::string& b);

} // namespace meso
