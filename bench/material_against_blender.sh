#!/usr/bin/env bash
# meso's material maps against Blender's Cycles bakes of the same asset, and what the whole
# material costs beside a normal + AO bake (docs/PERFORMANCE.md, "Engine-ready materials").
#   bench/material_against_blender.sh [OUT_DIR] [SIZE]
# Makes the two-part Blender asset (bench/blender_asset.py: a roughness / metallic texture on
# one material, an emission on the other), bakes roughness and emission with meso and with
# Blender (bench/blender_material.py: ROUGHNESS and EMIT passes, selected-to-active, the same
# straight rays and reach, no margin), and prints the mean absolute difference and correlation
# inside the islands. Then times, at 2048², a normal + AO bake against the whole material
# (normal, AO, base colour, roughness, metallic, an ORM pack, emission), three runs each,
# alternated. Blender is a bench tool only: never a test need.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-/tmp/meso-material}
SIZE=${2:-512}
MESO=${MESO:-build/bin/meso}
mkdir -p "$OUT/asset"
[[ -f $OUT/asset/high.glb ]] ||
    blender -b --factory-startup --python bench/blender_asset.py -- "$OUT/asset" >"$OUT/asset.log" 2>&1
EXTRUDE=0.05
"$MESO" bake --high "$OUT/asset/high.glb" --low "$OUT/asset/low.obj" -o "$OUT/meso.png" \
    --map normal --map roughness --map emissive --size "$SIZE" --padding 0 --rays straight \
    --extrude "$EXTRUDE" --samples 4 -q
[[ -f $OUT/blender_emissive.png ]] ||
    blender -b --factory-startup --python bench/blender_material.py -- "$OUT/asset/high.glb" \
        "$OUT/asset/low.obj" "$OUT" "$SIZE" "$EXTRUDE" >"$OUT/blender.log" 2>&1
PYTHONPATH=build/python /usr/bin/python3 - "$OUT" <<'PY'
import sys
import numpy as np
import meso
o = sys.argv[1]
read = lambda name: np.asarray(meso.read_image(f"{o}/{name}.png"), dtype=np.float64)
linear = lambda c: np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
inside = read("meso_normal")[..., :3].sum(axis=-1) > 0  # padding 0: zero outside the islands
def compare(name, a, b):
    a, b = a[inside].ravel(), b[inside].ravel()
    d = np.abs(a - b)
    print(f"{name:10s} texels {inside.sum():7d}  mean |meso - blender| {d.mean():.4f}"
          f"  median {np.median(d):.4f}  p90 {np.percentile(d, 90):.4f}"
          f"  correlation {np.corrcoef(a, b)[0, 1]:.4f}  means {a.mean():.4f} / {b.mean():.4f}")
compare("roughness", read("meso_roughness")[..., 0], read("blender_roughness")[..., 0])
compare("emission", linear(read("meso_emissive")[..., :3]), linear(read("blender_emissive")[..., :3]))
PY

# The whole material as Blender's glTF importer shows it: the high with its own materials and
# the low with the material --preset gltf baked, Cycles' Diffuse Color pass from one camera.
mkdir -p "$OUT/gltf" "$OUT/unreal"
"$MESO" bake --high "$OUT/asset/high.glb" --low "$OUT/asset/low.obj" -o "$OUT/unreal/asset.png" \
    --size 1024 --preset unreal -q
"$MESO" bake --high "$OUT/asset/high.glb" --low "$OUT/asset/low.obj" -o "$OUT/gltf/asset.png" \
    --size 1024 --preset gltf -q
echo "unreal: $(ls "$OUT/unreal" | tr '\n' ' ')"
echo "gltf: $(ls "$OUT/gltf" | tr '\n' ' ')"
node tests/reference/gltf_validate.js "$OUT/gltf/asset.gltf"; echo
[[ -f $OUT/render_low.exr ]] ||
    blender -b --factory-startup --python bench/blender_material_render.py -- "$OUT/asset/high.glb" \
        "$OUT/gltf/asset.gltf" "$OUT" 512 >"$OUT/render.log" 2>&1
PYTHONPATH=build/python /usr/bin/python3 - "$OUT" <<'PY'
import sys
import numpy as np
import meso
o = sys.argv[1]
high = np.asarray(meso.read_image(f"{o}/render_high.exr"), dtype=np.float64)
low = np.asarray(meso.read_image(f"{o}/render_low.exr"), dtype=np.float64)
both = (high[..., 3] > 0.999) & (low[..., 3] > 0.999)  # pixels both silhouettes cover fully
srgb = lambda c: np.where(c <= 0.0031308, 12.92 * c, 1.055 * np.clip(c, 0, None) ** (1 / 2.4) - 0.055)
d = np.abs(srgb(high[..., :3]) - srgb(low[..., :3]))[both] * 255
print(f"albedo render, {both.sum()} pixels both cover: mean |high - low| {d.mean():.2f} sRGB codes,"
      f" median {np.median(d):.2f}, 90th percentile {np.percentile(d, 90):.2f}")
PY

echo
echo "cost at 2048², median of 3 (wall seconds), load $(cut -d' ' -f1-3 /proc/loadavg)"
normal_ao=(--map normal --map ao)
whole=(--map normal --map ao --map base-color --map emissive --pack orm=ao,roughness,metallic)
declare -a a b
for run in 1 2 3; do
    for kind in a b; do
        if [[ $kind == a ]]; then args=("${normal_ao[@]}"); else args=("${whole[@]}"); fi
        start=$(date +%s.%N)
        "$MESO" bake --high "$OUT/asset/high.glb" --low "$OUT/asset/low.obj" -o "$OUT/cost_$kind.png" \
            --size 2048 "${args[@]}" -q
        t=$(echo "$(date +%s.%N) - $start" | bc)
        if [[ $kind == a ]]; then a+=("$t"); else b+=("$t"); fi
    done
done
median() { printf '%s\n' "$@" | sort -n | sed -n 2p; }
ma=$(median "${a[@]}") mb=$(median "${b[@]}")
printf "normal + ao          %.3f s\nwhole material       %.3f s  (%.2fx)\n" "$ma" "$mb" "$(echo "$mb / $ma" | bc -l)"
