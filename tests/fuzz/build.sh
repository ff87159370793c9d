#!/usr/bin/env bash
# Builds the fuzz targets (all, or those named) in build-fuzz/ with clang.
# Usage: tests/fuzz/build.sh [fuzz_TARGET...]
set -euo pipefail
cd "$(dirname "$0")/../.."
if [[ ! -f build-fuzz/build.ninja ]]; then
  cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ >/dev/null
fi
cmake --build build-fuzz -j "${MESO_JOBS:-$(nproc)}" ${1:+--target "$@"} >build-fuzz/build.log 2>&1 \
  || { tail -40 build-fuzz/build.log >&2; exit 1; }
