#!/usr/bin/env bash
# No command flags a normal map meso baked itself: the bake records its space and green
# convention in metadata, and detection counts only content texels (the bake leaves texels
# outside the UV islands black), so render, view and info take it as a tangent-space map.
set -uo pipefail
meso="${MESO_EXE:?}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# A quad whose UVs cover the middle quarter of the map, baked onto itself from a bumpy copy.
printf 'v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0.25 0.25\nvt 0.75 0.25\nvt 0.75 0.75\nvt 0.25 0.75\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n' \
    >"$out/low.obj"
python3 - "$out/high.obj" <<'PY'
import math, sys
n = 48
with open(sys.argv[1], "w") as f:
    for j in range(n + 1):
        for i in range(n + 1):
            x, y = -1 + 2 * i / n, -1 + 2 * j / n
            f.write(f"v {x} {y} {0.03 * math.sin(6 * x) * math.sin(5 * y)}\n")
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i + 1
            f.write(f"f {a} {a + 1} {a + n + 2}\nf {a} {a + n + 2} {a + n + 1}\n")
PY
"$meso" bake --high "$out/high.obj" --low "$out/low.obj" --extrude 0.1 --size 128 -o "$out/n.png" -q ||
    fail "bake"

"$meso" render --mesh "$out/low.obj" --normal "$out/n.png" -t normal --size 32x32 -o "$out/r.png" \
    2>"$out/err" >/dev/null || fail "render: $(cat "$out/err")"
! grep -q "normal map" "$out/err" || fail "render flags meso's own bake: $(cat "$out/err")"

"$meso" info "$out/n.png" --json >"$out/info.json" || fail "info"
grep -q '"kind": *"tangent-space normal map"' "$out/info.json" || fail "info: $(cat "$out/info.json")"

# Without the metadata (a copy through convert, which states only encoding and green), the
# guess from the content texels alone still finds a tangent-space map.
"$meso" convert "$out/n.png" -o "$out/c.png" -q || fail "convert"
"$meso" info "$out/c.png" --json >"$out/info_c.json" || fail "info of the copy"
grep -q '"kind_stated": *false' "$out/info_c.json" || fail "the copy still states its kind"
grep -q '"kind": *"tangent-space normal map"' "$out/info_c.json" ||
    fail "content-texel guess: $(cat "$out/info_c.json")"

if command -v xvfb-run >/dev/null; then
    xvfb-run -a -s "-screen 0 640x480x24" "$meso" view --mesh "$out/low.obj" --normal "$out/n.png" \
        -t normal --size 32x32 --screenshot "$out/v.png" 2>"$out/err" >/dev/null ||
        fail "view: $(cat "$out/err")"
    ! grep -q "normal map" "$out/err" || fail "view flags meso's own bake: $(cat "$out/err")"
fi
echo ok
