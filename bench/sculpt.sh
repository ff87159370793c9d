#!/usr/bin/env bash
# Sculpt-scale highs: whole `meso bake` runs over bench_sculpt's generated highs (a displaced
# cube-sphere of 1M, 16M, 100M triangles as binary PLY, and OBJ) onto its 3,888-triangle low,
# normal-only and normal + AO (16 rays), 4096², one line each: the stages' seconds (--json), the
# CPU seconds of the whole run (user + system, /usr/bin/time: steadier than wall time when
# other work shares the cores),
# the peak resident memory the bake reports, the estimate it stated beforehand, and bytes per
# high triangle: peak / triangles, and (peak − the same bake's peak with the low as its own
# high) / triangles, the memory each further triangle costs. Figures: docs/PERFORMANCE.md
# ("Sculpt-scale highs").
#
# Usage: bench/sculpt.sh [BUILD_DIR] [BASELINE_BUILD_DIR]
#   SIZES="1000000 16000000" (default) the high triangle counts; FORMATS="ply obj glb" (default ply)
#   MAPS="normal ao" (default both); WORK=/tmp/sculpt/bench (default) holds the meshes, each
#   removed once its runs are done. The baseline build runs the same cases, alternated, where
#   BASELINE_MAX triangles (default 16000000) allow: today's build needs ~207 bytes a triangle.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
BASE=${2:-}
SIZES=${SIZES:-"1000000 16000000"}
FORMATS=${FORMATS:-ply}
MAPS=${MAPS:-"normal ao"}
WORK=${WORK:-/tmp/sculpt/bench}
BASELINE_MAX=${BASELINE_MAX:-16000000}
mkdir -p "$WORK"
trap 'rm -f "$WORK"/high_* "$WORK"/out*' EXIT

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg), cores: $(nproc), $(grep MemAvailable /proc/meminfo | tr -s ' ')"
printf '%-8s %-30s %11s %6s %6s %6s %6s %7s %7s %9s %9s %7s %7s\n' build case triangles load bvh \
    rays write wall_s cpu_s peak_MB est_MB B/tri dB/tri

# One bake: prints "load bvh rays write wall cpu peak estimate" (seconds, bytes). The peak is the
# summary's own (VmHWM); a build whose summary has none gives /usr/bin/time's maximum RSS.
bake() { # exe high maps
    local exe=$1 high=$2 maps=$3 extra=()
    [[ $maps == ao ]] && extra=(--map normal --map ao --ao-rays 16)
    local start end
    start=$(date +%s.%N)
    /usr/bin/time -f '%U %S %M' -o "$WORK/time" "$exe" bake --high "$high" --low "$WORK/low.obj" \
        -o "$WORK/out.png" --size 4096 --extrude 0.05 --json -q "${extra[@]}" > "$WORK/out.json"
    end=$(date +%s.%N)
    python3 - "$WORK/out.json" "$WORK/time" "$start" "$end" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); s = j["seconds"]; m = j.get("memory", {})
t = open(sys.argv[2]).read().split()
peak = m.get("peak_bytes") or int(t[-1]) * 1024
print("%.2f %.2f %.2f %.2f %.2f %.2f %d %d" % (s["load"], s["bvh"], s["rays"], s["write"],
      float(sys.argv[4]) - float(sys.argv[3]), float(t[-3]) + float(t[-2]), peak,
      m.get("estimated_bytes", 0)))
PY
}

"$BUILD/bin/bench_sculpt" make "$WORK" 12 ply > /dev/null # writes low.obj
declare -A fixed
for maps in $MAPS; do
    for exe in "$BUILD/bin/meso" ${BASE:+"$BASE/bin/meso"}; do
        read -r _ _ _ _ _ _ peak _ <<<"$(bake "$exe" "$WORK/low.obj" "$maps")"
        fixed[$exe,$maps]=$peak
    done
done

for size in $SIZES; do
    for format in $FORMATS; do
        "$BUILD/bin/bench_sculpt" make "$WORK" "$size" "$format" > "$WORK/made.txt"
        triangles=$(sed -E 's/.*: ([0-9]+) triangles.*/\1/' "$WORK/made.txt")
        high=$WORK/high_$size.$format
        for maps in $MAPS; do
            exes=("$BUILD/bin/meso")
            [[ -n $BASE && $size -le $BASELINE_MAX ]] && exes=("$BASE/bin/meso" "$BUILD/bin/meso")
            for exe in "${exes[@]}"; do
                name=new; [[ $exe == "$BASE/bin/meso" ]] && name=baseline
                read -r load bvh rays write wall cpu peak estimate <<<"$(bake "$exe" "$high" "$maps")"
                label="$format $maps$( [[ $maps == ao ]] && echo ' (normal+ao 16)' || echo '')"
                python3 -c "
import sys
t, peak, est, fixed = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
print('%-8s %-30s %11d %6s %6s %6s %6s %7s %7s %9.0f %9.0f %7.1f %7.1f' % (sys.argv[5], sys.argv[6],
      t, sys.argv[7], sys.argv[8], sys.argv[9], sys.argv[10], sys.argv[11], sys.argv[12],
      peak / 1e6, est / 1e6, peak / t, (peak - fixed) / t))" "$triangles" "$peak" "${estimate:-0}" \
                    "${fixed[$exe,$maps]}" "$name" "$label" "$load" "$bvh" "$rays" "$write" "$wall" "$cpu"
            done
        done
        rm -f "$high"
    done
done
