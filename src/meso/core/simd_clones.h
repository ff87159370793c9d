// Lane loops (16-wide structure-of-arrays code that the compiler vectorizes) built once per x86
// vector width and picked when the program loads (GCC's function multiversioning: an ifunc
// resolver reads the CPU's features), so one portable binary runs AVX-512 or AVX2 code where the
// CPU has it and SSE2 code elsewhere. Files that use it build with -ffp-contract=off: no clone
// fuses a multiply and an add, so every clone computes the same IEEE operations in the same
// order and gives the same bits as the others and as the scalar code.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define MESO_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define MESO_SIMD_CLONES
#endif
