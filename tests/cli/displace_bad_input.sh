#!/usr/bin/env bash
# meso render with the displacement techniques: bad input gives one clear line, the documented
# exit code and no output file; absurd step counts are clamped with a warning.
set -uo pipefail
meso="${MESO_EXE:?}"
src="${MESO_SOURCE_DIR:?}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
mesh="$src/data/sample/sphere.obj"
height="$src/data/sample/bricks_height.png"
fail() { echo "FAIL: $*"; exit 1; }

expect() { # expect CODE MESSAGE ARGS...: exit code, a substring of stderr, no file written
    local code="$1" message="$2"
    shift 2
    "$meso" render "$@" -o "$out/x.png" 2>"$out/err" >/dev/null
    local rc=$?
    [[ $rc -eq $code ]] || fail "exit $rc, wanted $code for: $* ($(cat "$out/err"))"
    grep -qF -- "$message" "$out/err" || fail "stderr lacks '$message' for: $* ($(cat "$out/err"))"
    [[ ! -e "$out/x.png" ]] || fail "wrote a file for: $*"
}

expect 2 "error: technique 'pom' needs a height map (--height)" --mesh "$mesh" --technique pom
expect 2 "needs a positive height scale (--height-scale), got 0" --mesh "$mesh" --height "$height" \
    --technique relief --height-scale 0
expect 2 "needs a positive height scale (--height-scale), got -0.1" --mesh "$mesh" \
    --height "$height" --technique shell --height-scale -0.1
expect 2 "did you mean 'relief'?" --mesh "$mesh" --height "$height" \
    --technique reliefs

# A quad with uvs but no normals: shell and tessellation extrude along the vertex normals.
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n' \
    >"$out/bare.obj"
for technique in shell tessellation; do
    expect 3 "error: technique '$technique' needs vertex normals, and the mesh has none '$out/bare.obj'" \
        --mesh "$out/bare.obj" --height "$height" --technique "$technique"
done
# The per-pixel methods need no vertex normals from the file (they are computed, with a warning).
"$meso" render --mesh "$out/bare.obj" --height "$height" --technique pom --size 16x16 \
    -o "$out/pom.png" 2>"$out/err" >/dev/null || fail "pom without normals: $(cat "$out/err")"

"$meso" render --mesh "$mesh" --height "$height" --technique steep --size 32x32 \
    --param max-steps=100000 --param min-steps=0 -o "$out/ok.png" 2>"$out/err" >/dev/null ||
    fail "clamped steps should render: $(cat "$out/err")"
grep -qF "warning: max-steps 100000 is outside [1, 1024]; using 1024" "$out/err" ||
    fail "no clamp warning for max-steps: $(cat "$out/err")"
grep -qF "warning: min-steps 0 is outside [1, 1024]; using 1" "$out/err" ||
    fail "no clamp warning for min-steps: $(cat "$out/err")"
[[ -s "$out/ok.png" ]] || fail "no image written"
echo ok
