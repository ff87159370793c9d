#!/usr/bin/env bash
# Compiles every stage of the displacement techniques (shaders/displace/*) with the Khronos
# reference front end, once plain and once as the fetch-counting variant, after resolving
# `#include "name"` (names relative to shaders/) as the renderer's include mechanism does.
set -euo pipefail
shaders="${MESO_SOURCE_DIR:?}/shaders"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

# Prints FILE with each `#include "x"` replaced by shaders/x, recursively.
resolve() {
    local line
    while IFS= read -r line || [[ -n "$line" ]]; do
        if [[ "$line" =~ ^[[:space:]]*#include[[:space:]]+\"([^\"]+)\" ]]; then
            resolve "$shaders/${BASH_REMATCH[1]}"
        else
            printf '%s\n' "$line"
        fi
    done <"$1"
}

count=0
for stage in "$shaders"/displace/*.{vert,tesc,tese,geom,frag}; do
    name="$(basename "$stage")"
    resolve "$stage" >"$scratch/$name"
    glslangValidator "$scratch/$name" >"$scratch/log" || { cat "$scratch/log"; echo "FAIL $name"; exit 1; }
    glslangValidator -l -DMESO_COUNT_FETCHES "$scratch/$name" >"$scratch/log" ||
        { cat "$scratch/log"; echo "FAIL $name (counting fetches)"; exit 1; }
    count=$((count + 1))
done
[[ $count -ge 14 ]] || { echo "expected at least 14 stages, found $count"; exit 1; }
echo "ok: $count displacement shader stages compile"
