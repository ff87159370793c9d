#!/usr/bin/env bash
# The layering holds on the tree, and the check catches a deliberately forbidden include.
set -euo pipefail
check=$MESO_SOURCE_DIR/tools/check_module_includes.sh
graph=$MESO_BINARY_DIR/module_graph.txt
"$check" "$MESO_SOURCE_DIR/src" "$graph"

tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cp -r "$MESO_SOURCE_DIR/src/meso" "$tmp/meso"
# core sits under everything: it may not include the renderer.
sed -i '1a #include <meso/render/scene.h>' "$tmp/meso/core/image.cpp"
# library code may not include the benchmarks' support code.
sed -i '1a #include <meso_support/core/markdown_section.h>' "$tmp/meso/maps/encoding.cpp"
if out=$("$check" "$tmp" "$graph"); then
    echo "the check passed a tree with forbidden includes"; exit 1
fi
grep -q "core/image.cpp:2: module 'core' includes <meso/render/...>" <<<"$out" ||
    { echo "missing the render include in: $out"; exit 1; }
grep -q "maps/encoding.cpp:2: library code of module 'maps'" <<<"$out" ||
    { echo "missing the support include in: $out"; exit 1; }
echo "forbidden includes caught"
