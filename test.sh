#!/usr/bin/env bash
# Runs every test through CTest.
# Usage: ./test.sh              the suite on build/ (made by ./setup.sh)
#        ./test.sh --sanitize   the same suite built with AddressSanitizer + UBSan (build-asan/)
#        ./test.sh --fuzz [SECONDS]   every reader's libFuzzer target for SECONDS each (default
#                                  20) under ASan + UBSan, after its regression inputs
#                                  (tests/fuzz/smoke.sh; build-fuzz/, built with clang)
#        extra arguments go to ctest (for example -R Tangent)
set -euo pipefail
cd "$(dirname "$0")"
# ccache (when installed) keys objects by paths relative to the checkout, so a fresh clone
# reuses what any other checkout of meso on this machine compiled. The sanitized and fuzz
# builds compile with -g, which makes ccache hash the checkout's folder too unless told not
# to; their debug info then names source files relative to the checkout that compiled them,
# which is all a sanitizer's stack trace needs.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
export CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-true}
if [[ "${1:-}" == "--fuzz" ]]; then
  exec tests/fuzz/smoke.sh "${2:-20}"
fi
BUILD=build
if [[ "${1:-}" == "--sanitize" ]]; then
  shift
  BUILD=build-asan
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMESO_SANITIZE=ON -DMESO_BUILD_BENCH=OFF >/dev/null
  export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  export MESO_SANITIZED=1
fi
cmake --build "$BUILD" -j "${MESO_JOBS:-$(nproc)}"
ctest --test-dir "$BUILD" -j "${MESO_JOBS:-$(nproc)}" --output-on-failure --timeout 900 "$@"
