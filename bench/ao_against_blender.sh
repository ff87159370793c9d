#!/usr/bin/env bash
# meso's AO against Blender's Cycles AO bake of the same Blender-made asset, for the comparison
# in docs/ALGORITHMS.md ("AO as others define it"). Needs `blender` (Debian's package).
# Usage: bench/ao_against_blender.sh [BUILD_DIR] [OUT_DIR]   (defaults build/, build/ao_blender)
# Bakes 1024², 64 rays, distance 0.35, cage 0.03 with both; Blender into a Non-Color and into an
# sRGB image. Prints, over the texels inside the islands (both covered, two texels in from the
# edge), each Blender image's mean and its correlation with meso's, and the sRGB image decoded.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
OUT=${2:-$BUILD/ao_blender}
mkdir -p "$OUT"
[[ -f $OUT/high.obj ]] || blender -b --factory-startup --python bench/blender_asset.py -- "$OUT" >"$OUT/asset.log" 2>&1
"$BUILD/bin/meso" bake --high "$OUT/high.obj" --low "$OUT/low.obj" -o "$OUT/meso_ao.png" --size 1024 \
  --map ao --ao-rays 64 --ao-distance 0.35 --extrude 0.03 --padding 0 -q
for space in Non-Color sRGB; do
  blender -b --factory-startup --python bench/blender_ao.py -- "$OUT/high.obj" "$OUT/low.obj" \
    "$OUT/blender_$space.png" 1024 64 0.35 0.03 "$space" >"$OUT/blender_$space.log" 2>&1
done
for f in meso_ao blender_Non-Color blender_sRGB; do oiiotool "$OUT/$f.png" --ch 0 -o "$OUT/$f.pgm"; done
/usr/bin/python3 - "$OUT" <<'PY'
import sys
import numpy as np

def pgm(path):
    data = open(path, "rb").read()
    magic, size, depth, pixels = data.split(b"\n", 3)
    w, h = map(int, size.split())
    return np.frombuffer(pixels, dtype=np.uint8).reshape(h, w).astype(float)

out = sys.argv[1]
meso = pgm(out + "/meso_ao.pgm")
for space in ("Non-Color", "sRGB"):
    blender = pgm(out + "/blender_%s.pgm" % space)
    covered = (meso > 0) & (blender > 0)
    inside = covered.copy()
    for dy in range(-2, 3):
        for dx in range(-2, 3):
            inside &= np.roll(np.roll(covered, dy, 0), dx, 1)
    m, b = meso[inside], blender[inside]
    c = b / 255
    decoded = 255 * np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    print("%-9s texels %d  meso mean %.2f  blender mean %.2f  correlation %.4f  "
          "decoded from sRGB: mean %.2f correlation %.4f"
          % (space, inside.sum(), m.mean(), b.mean(), np.corrcoef(m, b)[0, 1], decoded.mean(),
             np.corrcoef(m, decoded)[0, 1]))
PY
