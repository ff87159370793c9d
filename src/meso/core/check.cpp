#include <meso/core/check.h>

#include <cstdio>
#include <cstdlib>

namespace meso::detail {

void checkFailed(const char* expression, const char* message, const char* file, int line) {
    std::fprintf(stderr, "meso: internal check failed: %s (%s) at %s:%d\n", message, expression,
                 file, line);
    std::abort();
}

} // namespace meso::detail
