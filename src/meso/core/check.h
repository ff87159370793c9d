// MESO_CHECK: a programmer-error assertion that stays on in release builds. Use it at public
// entry points to state a contract (a stride of 0, an index count not divisible by 3), never in
// inner loops and never for problems that come from input files (those return Result).
#pragma once

namespace meso::detail {
[[noreturn]] void checkFailed(const char* expression, const char* message, const char* file,
                              int line);
}

#define MESO_CHECK(cond, message)                                                                  \
    do {                                                                                           \
        if (!(cond)) ::meso::detail::checkFailed(#cond, message, __FILE__, __LINE__);              \
    } while (0)
