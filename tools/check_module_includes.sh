#!/usr/bin/env bash
# Checks meso's layering: every `#include <meso/X/...>` in src/meso/M/ must name M itself or a
# module M's CMake target links (directly or through the modules it links), as written by
# src/meso/CMakeLists.txt into the build's module_graph.txt. Library files (not *_test.cpp) may
# include neither <meso_support/...> nor test headers (gtest, tests/support).
# Usage: check_module_includes.sh SRC_DIR MODULE_GRAPH   (exit 1 and one line per violation)
set -euo pipefail
src=$1 graph=$2
[[ -f $graph ]] || { echo "error: no module graph '$graph' (configure the build first)"; exit 2; }

declare -A deps
while IFS=': ' read -r module rest; do
    [[ -n $module ]] && deps[$module]=$rest
done < <(sed 's/:/: /' "$graph")

# The modules `m` may include: itself and every module reachable through its links.
reachable() {
    local -A seen=([$1]=1)
    local queue=("$1") m d
    while ((${#queue[@]})); do
        m=${queue[0]} queue=("${queue[@]:1}")
        for d in ${deps[$m]:-}; do
            [[ -n ${seen[$d]:-} ]] || { seen[$d]=1; queue+=("$d"); }
        done
    done
    echo "${!seen[@]}"
}

violations=0 files=0
for dir in "$src"/meso/*/; do
    module=$(basename "$dir")
    if [[ -z ${deps[$module]+x} ]]; then
        echo "error: src/meso/$module/ is not a module of the graph (add it to src/meso/CMakeLists.txt)"
        violations=$((violations + 1)); continue
    fi
    allowed=" $(reachable "$module") "
    while IFS= read -r -d '' file; do
        files=$((files + 1))
        is_test=0; [[ $file == *_test.cpp ]] && is_test=1
        while IFS=: read -r line text; do
            if [[ $text =~ \<meso/([a-z_]+)/ ]]; then
                target=${BASH_REMATCH[1]}
                if [[ $allowed != *" $target "* ]]; then
                    echo "${file#"$src"/}:$line: module '$module' includes <meso/$target/...>, which meso_$module does not link"
                    violations=$((violations + 1))
                fi
            elif ((!is_test)) && [[ $text =~ \<meso_support/|\<gtest/|\"support/ ]]; then
                echo "${file#"$src"/}:$line: library code of module '$module' includes test or benchmark support: ${text}"
                violations=$((violations + 1))
            fi
        done < <(grep -n '^[[:space:]]*#[[:space:]]*include' "$file" || true)
    done < <(find "$dir" -type f \( -name '*.cpp' -o -name '*.h' \) -print0)
done
if ((violations)); then
    echo "$violations include(s) break the module graph"
    exit 1
fi
echo "$files files in ${#deps[@]} modules include only what their targets link"
