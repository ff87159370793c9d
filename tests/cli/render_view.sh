#!/usr/bin/env bash
# meso render and meso view end to end: the viewer's screenshot under Xvfb equals meso render
# of the same scene; bad input gives one error line, the documented exit code and no file.
set -uo pipefail
MESO=${MESO_EXE:?}
SRC=${MESO_SOURCE_DIR:?}
DIR=$(mktemp -d "${MESO_BINARY_DIR:-/tmp}/render_view.XXXXXX")
trap 'rm -rf "$DIR"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

expect() { # expect CODE MESSAGE-FRAGMENT ARGS...
  local code=$1 fragment=$2; shift 2
  "$MESO" "$@" >"$DIR/out" 2>"$DIR/err"; local rc=$?
  [[ $rc == "$code" ]] || fail "meso $* exited $rc, expected $code: $(cat "$DIR/err")"
  grep -q -- "$fragment" "$DIR/err" || fail "meso $*: stderr lacks '$fragment': $(cat "$DIR/err")"
}

SPHERE=$SRC/data/sample/sphere.obj
HEIGHT=$SRC/data/sample/bricks_height.png
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n' >"$DIR/no_uvs.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n' >"$DIR/no_normals.obj"

# Bad input.
expect 3 "error: " render --mesh "$DIR/missing.obj" -o "$DIR/a.png"
expect 3 "technique 'bump' needs UVs" render --mesh "$DIR/no_uvs.obj" -t bump --height "$HEIGHT" -o "$DIR/a.png"
expect 2 "needs a normal map" render --mesh "$SPHERE" -t normal -o "$DIR/a.png"
expect 3 "missing.png" render --mesh "$SPHERE" -t bump --height "$DIR/missing.png" -o "$DIR/a.png"
expect 2 "did you mean 'phong'" render --mesh "$SPHERE" -t phnog -o "$DIR/a.png"
expect 4 "error: " render --mesh "$SPHERE" -t bump --height "$HEIGHT" -o "$HEIGHT"
expect 2 "has no parameter" render --mesh "$SPHERE" --param nope=1 -o "$DIR/a.png"
[[ ! -e "$DIR/a.png" ]] || fail "a failed render wrote its output"
expect 0 "has no normals" render --mesh "$DIR/no_normals.obj" --size 64x64 -o "$DIR/b.png"
[[ -s "$DIR/b.png" ]] || fail "no image for a mesh without normals"
# A normal map tagged sRGB is read as linear data, with a warning.
"$MESO" height2normal "$HEIGHT" -o "$DIR/n.png" || fail "height2normal"
oiiotool "$DIR/n.png" --attrib oiio:ColorSpace sRGB -o "$DIR/n_srgb.png" || fail "oiiotool"
expect 0 "is tagged sRGB" render --mesh "$SPHERE" -t normal --normal "$DIR/n_srgb.png" --size 64x64 -o "$DIR/c.png"
"$MESO" render --mesh "$SPHERE" -t normal --normal "$DIR/n.png" --size 64x64 -o "$DIR/d.png" -q || fail "render"
cmp -s "$DIR/c.png" "$DIR/d.png" || fail "an sRGB-tagged normal map was not read as linear data"
# Where GL_NV_register_combiners is absent (Mesa), nv-combiners is a missing feature.
"$MESO" render --mesh "$SPHERE" -t nv-combiners --normal "$DIR/n.png" --size 16x16 \
  -o "$DIR/nv.png" 2>"$DIR/err" >/dev/null
rc=$?
if [[ $rc != 0 ]]; then
  [[ $rc == 5 ]] || fail "nv-combiners exited $rc, expected 5: $(cat "$DIR/err")"
  grep -q "needs GL_NV_register_combiners" "$DIR/err" || fail "nv-combiners: $(cat "$DIR/err")"
  [[ ! -e "$DIR/nv.png" ]] || fail "nv-combiners wrote an image without the extension"
  if command -v xvfb-run >/dev/null; then
    xvfb-run -a -s "-screen 0 640x480x24" "$MESO" view --mesh "$SPHERE" -t nv-combiners \
      --normal "$DIR/n.png" --size 16x16 --screenshot "$DIR/nv_view.png" 2>"$DIR/err" >/dev/null
    rc=$?
    [[ $rc == 5 ]] || fail "meso view -t nv-combiners exited $rc, expected 5: $(cat "$DIR/err")"
  fi
fi

# The old name normal-world gives today's normal, with a one-line notice.
expect 0 "technique 'normal-world' is now called 'normal'" render --mesh "$SPHERE" -t normal-world \
  --normal "$DIR/n.png" --size 64x64 -o "$DIR/e.png"
cmp -s "$DIR/d.png" "$DIR/e.png" || fail "normal-world and normal differ"
[[ $(grep -c . "$DIR/err") == 1 ]] || fail "the rename notice is not one line: $(cat "$DIR/err")"

# Repeatable, and the viewer's screenshot equals the offscreen render.
ARGS=(--mesh "$SPHERE" --height "$HEIGHT" -t bump --size 200x150)
"$MESO" render "${ARGS[@]}" -o "$DIR/r1.png" || fail "render"
"$MESO" render "${ARGS[@]}" -o "$DIR/r2.png" || fail "render"
cmp -s "$DIR/r1.png" "$DIR/r2.png" || fail "two renders of one scene differ"
if command -v xvfb-run >/dev/null; then
  xvfb-run -a -s "-screen 0 640x480x24" "$MESO" view "${ARGS[@]}" --screenshot "$DIR/v.png" \
    --frames 3 || fail "meso view --screenshot"
  idiff -fail 0.008 -failpercent 0.5 "$DIR/v.png" "$DIR/r1.png" >"$DIR/idiff" ||
    fail "viewer screenshot differs from meso render: $(cat "$DIR/idiff")"
fi
echo PASS
