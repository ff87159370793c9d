#!/usr/bin/env bash
# Every C++ file of meso's own follows .clang-format.
set -euo pipefail
cd "$MESO_SOURCE_DIR"
mapfile -t files < <(git ls-files '*.cpp' '*.h' 2>/dev/null || find src apps tests bench -name '*.cpp' -o -name '*.h')
clang-format --dry-run -Werror "${files[@]}"
echo "${#files[@]} files formatted"
