#!/usr/bin/env bash
# Throughput of `meso batch --jobs K` on many small jobs: 16 height2normal and 16 convert jobs
# of 512² maps, each case the best of 3 runs (--force, so every run does all the work). Prints
# one line per case with its jobs per second and the ratio to --jobs 1, measured in this run.
# Usage: bench/batch_throughput.sh [build/bin/meso]
set -euo pipefail
meso="$(realpath "${1:-build/bin/meso}")"
src="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
oiiotool "$src/data/sample/bricks_height.png" --resize 512x512 -o h.png
"$meso" -q height2normal h.png -o n.png
python3 - >manifest.json <<'PY'
import json
jobs = []
for i in range(16):
    jobs.append({"command": "height2normal", "input": "h.png", "output": f"out/h{i}.png",
                 "filter": ["central", "sobel", "scharr"][i % 3], "height-scale": 2 + i})
    jobs.append({"command": "convert", "input": "n.png", "output": f"out/c{i}.png",
                 "encoding": ["rgb16", "oct16", "rg8", "rgb8"][i % 4], "y": "dx"})
json.dump({"jobs": jobs}, open(1, "w"))
PY
mkdir out
best() { # best K: the fastest of 3 runs of the manifest with --jobs K, in seconds
    local t b=1e9
    for _ in 1 2 3; do
        t=$( { /usr/bin/time -f %e "$meso" -q batch manifest.json --force --jobs "$1" >/dev/null; } 2>&1 )
        b=$(python3 -c "print(min($b, $t))")
    done
    echo "$b"
}
base=$(best 1)
for k in 1 2; do
    t=$( ((k == 1)) && echo "$base" || best "$k")
    python3 -c "print(f'batch 32 jobs 512² --jobs $k: {$t:.2f} s, {32 / $t:.1f} jobs/s, ' \
                      f'{$base / $t:.2f}x of --jobs 1')"
done
