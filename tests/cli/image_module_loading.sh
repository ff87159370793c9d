#!/usr/bin/env bash
# OpenImageIO lives in meso_oiio.so, opened only when a format other than PNG is read or
# written: a PNG-only run never loads it (nor its ~260 libraries), a TIFF run does, and without
# the module a TIFF run fails with one line and exit code 5 while PNG runs still work.
set -uo pipefail
meso="${MESO_EXE:?}"
src="${MESO_SOURCE_DIR:?}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
height="$src/data/sample/bricks_height.png"

LD_DEBUG=files "$meso" height2normal "$height" -o "$out/n.png" -q 2> "$out/png.log" ||
    fail "height2normal to PNG failed: $(grep -v '^ *[0-9]*:' "$out/png.log")"
! grep -q 'libOpenImageIO' "$out/png.log" || fail "a PNG-only run loaded OpenImageIO"

LD_DEBUG=files "$meso" height2normal "$height" -o "$out/n.tif" -q 2> "$out/tif.log" ||
    fail "height2normal to TIFF failed: $(grep -v '^ *[0-9]*:' "$out/tif.log")"
grep -q 'meso_oiio.so' "$out/tif.log" || fail "a TIFF run did not load meso_oiio.so"
[[ -s "$out/n.tif" ]] || fail "no TIFF written"

# The module missing (an explicit module path is the only one tried): PNG still works, TIFF
# fails with one line naming the module, exit code 5, and writes nothing.
MESO_OIIO_MODULE=/nonexistent/meso_oiio.so "$meso" info "$out/n.png" > /dev/null ||
    fail "PNG info needs the module"
MESO_OIIO_MODULE=/nonexistent/meso_oiio.so "$meso" height2normal "$height" -o "$out/m.tif" \
    > /dev/null 2> "$out/err"
rc=$?
[[ $rc -eq 5 ]] || fail "exit $rc without the module, wanted 5 ($(cat "$out/err"))"
[[ $(wc -l < "$out/err") -eq 1 ]] || fail "more than one error line: $(cat "$out/err")"
grep -q "meso_oiio.so" "$out/err" || fail "error does not name the module: $(cat "$out/err")"
[[ ! -e "$out/m.tif" ]] || fail "wrote a TIFF without the module"
echo ok
