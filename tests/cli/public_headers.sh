#!/usr/bin/env bash
# The public/private split holds on the tree, and the check catches an example that includes a
# private header and a module header that reaches into another module.
set -euo pipefail
check=$MESO_SOURCE_DIR/tools/check_public_headers.sh
"$check" "$MESO_SOURCE_DIR"

tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/src"
cp -r "$MESO_SOURCE_DIR/include" "$MESO_SOURCE_DIR/examples" "$tmp/"
cp -r "$MESO_SOURCE_DIR/src/meso" "$tmp/src/meso"
sed -i '1a #include <meso/bake/packet_rays.h>' "$tmp/examples/bake.cpp"
sed -i '$a #include <meso/io/image/image_io.h>' "$tmp/include/meso/maps.h"
if out=$("$check" "$tmp"); then
    echo "the check passed a tree that breaks the split"; exit 1
fi
grep -q "examples/bake.cpp:2: includes the private header <meso/bake/packet_rays.h>" <<<"$out" ||
    { echo "missing the example's private include in: $out"; exit 1; }
grep -q "include/meso/maps.h:.*<meso/io/image/image_io.h> of another module" <<<"$out" ||
    { echo "missing the cross-module include in: $out"; exit 1; }
echo "forbidden includes caught"
