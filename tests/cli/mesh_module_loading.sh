#!/usr/bin/env bash
# Assimp lives in meso_assimp.so, opened only when a mesh format meso does not read itself is
# read: an OBJ run never loads it (nor Assimp's libraries), an OFF run does, and without the
# module an OFF run fails with one line and exit code 5 while OBJ runs still work.
set -uo pipefail
meso="${MESO_EXE:?}"
src="${MESO_SOURCE_DIR:?}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
obj="$src/data/sample/sphere.obj"
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n' > "$out/quad.off"

LD_DEBUG=files "$meso" info "$obj" > /dev/null 2> "$out/obj.log" ||
    fail "info on an OBJ failed: $(grep -v '^ *[0-9]*:' "$out/obj.log")"
! grep -q 'libassimp' "$out/obj.log" || fail "an OBJ run loaded Assimp"

LD_DEBUG=files "$meso" info "$out/quad.off" > "$out/off.txt" 2> "$out/off.log" ||
    fail "info on an OFF file failed: $(grep -v '^ *[0-9]*:' "$out/off.log")"
grep -q 'meso_assimp.so' "$out/off.log" || fail "an OFF run did not load meso_assimp.so"
grep -Eq 'triangles +2' "$out/off.txt" || fail "OFF quad is not 2 triangles: $(cat "$out/off.txt")"

# The module missing (an explicit module path is the only one tried): OBJ still works, OFF
# fails with one line naming the module and exit code 5.
MESO_ASSIMP_MODULE=/nonexistent/meso_assimp.so "$meso" info "$obj" > /dev/null ||
    fail "OBJ info needs the module"
MESO_ASSIMP_MODULE=/nonexistent/meso_assimp.so "$meso" info "$out/quad.off" > /dev/null \
    2> "$out/err"
rc=$?
[[ $rc -eq 5 ]] || fail "exit $rc without the module, wanted 5 ($(cat "$out/err"))"
[[ $(wc -l < "$out/err") -eq 1 ]] || fail "more than one error line: $(cat "$out/err")"
grep -q "meso_assimp.so" "$out/err" || fail "error does not name the module: $(cat "$out/err")"
echo ok
