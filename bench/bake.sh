#!/usr/bin/env bash
# Whole-run timings of `meso bake` on the benchmark pair (bench_bake make-pair), the ray stage
# against a bare Embree loop in the same run (bench_bake rays), and Blender's Cycles baker on
# the same pair where `blender` is installed. Figures and commands: docs/PERFORMANCE.md (## Baker).
# Usage: bench/bake.sh [BUILD_DIR]   (default build/); SKIP_BLENDER=1 leaves Blender out (its
# three bakes take minutes).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
PAIR=$BUILD/bench_bake
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
[[ -f $PAIR/high.obj && -f $PAIR/low.obj ]] || "$BUILD/bin/bench_bake" make-pair "$PAIR"

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg), cores: $(nproc)"
printf '%-24s %8s %8s %8s %9s   %s\n' case wall_s user_s sys_s peak_MB "meso stages (s)"
run() { # name, meso bake arguments...
    local name=$1; shift
    /usr/bin/time -f '%e %U %S %M' -o "$OUT/time" "$BUILD/bin/meso" bake --high "$PAIR/high.obj" \
        --low "$PAIR/low.obj" --extrude 0.02 --json -q "$@" > "$OUT/json"
    read -r wall user sys rss < "$OUT/time"
    local stages
    stages=$(python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); s=j["seconds"]; print("load %.2f bvh %.2f rays %.2f pad %.2f write %.2f, %.2f Mrays/s" % (s["load"], s["bvh"], s["rays"], s["pad"], s["write"], j["rays_per_second"]/1e6))' "$OUT/json")
    printf '%-24s %8.2f %8.2f %8.2f %9.0f   %s\n' "$name" "$wall" "$user" "$sys" "$((rss / 1024))" "$stages"
}
run "meso 2048² 1 spp" --size 2048 --samples 1 -o "$OUT/n2k.png"
run "meso 2048² 16 spp" --size 2048 --samples 16 -o "$OUT/n2k16.png"
run "meso 4096² 1 spp" --size 4096 --samples 1 -o "$OUT/n4k.png"

echo
"$BUILD/bin/bench_bake" rays "$PAIR" 2048 1
echo
"$BUILD/bin/bench_bake" groups "$PAIR" 2048

if [[ ${SKIP_BLENDER:-0} == 1 ]]; then
    echo "blender: skipped (SKIP_BLENDER=1)"
elif command -v blender > /dev/null; then
    echo
    for args in "2048 1" "2048 16" "4096 1"; do
        set -- $args
        /usr/bin/time -f '%e %U %S %M' -o "$OUT/time" blender -b --factory-startup \
            --python bench/blender_bake.py -- "$PAIR/high.obj" "$PAIR/low.obj" "$OUT/blender.png" "$1" "$2" \
            > "$OUT/blender.log" 2>&1 || { tail -5 "$OUT/blender.log"; continue; }
        read -r wall user sys rss < "$OUT/time"
        printf '%-24s %8.2f %8.2f %8.2f %9.0f   %s\n' "blender ${1}² $2 spp" "$wall" "$user" "$sys" \
            "$((rss / 1024))" "$(grep '^blender-bake' "$OUT/blender.log" | cut -d' ' -f2-)"
    done
else
    echo "blender: not installed (apt-get install blender), no side-by-side run"
fi
