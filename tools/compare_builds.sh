#!/usr/bin/env bash
# Runs the same fixed set of meso commands with two builds and compares every output byte for
# byte: bakes (normal, height, AO, several maps, --udim), height2normal, normal2height,
# convert, mips and render, at fixed thread counts. For restructuring changes that must not
# change a single output.
# TIMES=N also times a 2048² bake (normal + AO, 4 rays) N times with each build, alternated:
# a restructuring should leave its wall and CPU seconds within the noise.
# Usage: [TIMES=N] tools/compare_builds.sh OLD_MESO NEW_MESO [WORK_DIR]
set -euo pipefail
old=$1 new=$2
work=${3:-$(mktemp -d)}
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$work/in" "$work/old" "$work/new"

# Inputs: the sample sphere as the low mesh, a bumpy denser sphere as the high one, and the
# low mesh with half its UVs moved to UDIM tile 1002.
python3 - "$root/data/sample/sphere.obj" "$work/in" <<'PY'
import math, sys
src, out = sys.argv[1], sys.argv[2]
lines = open(src).read().splitlines()
with open(out + "/udim.obj", "w") as f:
    for line in lines:
        if line.startswith("vt "):
            u, v = map(float, line.split()[1:3])
            if u > 0.5: u += 1.0
            line = "vt %.6f %.6f" % (u, v)
        f.write(line + "\n")
rings, segments = 96, 192
with open(out + "/high.obj", "w") as f:
    for i in range(rings + 1):
        t = math.pi * i / rings
        for j in range(segments + 1):
            p = 2 * math.pi * j / segments
            r = 1.02 + 0.015 * math.sin(7 * t) * math.sin(9 * p)
            f.write("v %.6f %.6f %.6f\n" % (r * math.sin(t) * math.cos(p), r * math.cos(t),
                                            r * math.sin(t) * math.sin(p)))
    for i in range(rings):
        for j in range(segments):
            a = i * (segments + 1) + j + 1
            b = a + segments + 1
            f.write("f %d %d %d\nf %d %d %d\n" % (a, b, b + 1, a, b + 1, a + 1))
PY
cp "$root/data/sample/sphere.obj" "$work/in/low.obj"
cp "$root/data/sample/bricks_height.png" "$work/in/height.png"

run() { # run DIR ARGS...: one command with each build, outputs under DIR
    local name=$1; shift
    for side in old new; do
        local exe=$old; [[ $side == new ]] && exe=$new
        mkdir -p "$work/$side/$name"
        (cd "$work/$side/$name" && "$exe" "$@" -q > stdout.txt 2> stderr.txt) ||
            { echo "$side build failed on: $*"; cat "$work/$side/$name/stderr.txt"; exit 1; }
    done
}
in=$work/in
bake="bake --high $in/high.obj --low $in/low.obj --size 256 --extrude 0.05"
run bake_normal $bake -o n.png --threads 1
run bake_maps $bake -o m.png --map normal --map height --map ao --ao-rays 8 --samples 4 --threads 2
run bake_16 $bake -o h.png --map height --map object-normal --bits 16 --y dx --threads 2
run bake_udim bake --high $in/high.obj --low $in/udim.obj --size 128 --extrude 0.05 --udim \
    -o u.png --map normal --map height --threads 2
run h2n height2normal $in/height.png -o n.png --filter sobel --height-scale 4 --threads 2
run h2n_rg height2normal $in/height.png -o n16.png --encoding rg16 --y dx --threads 1
run n2h normal2height "$work/old/h2n/n.png" -o h.png --threads 2
run convert convert "$work/old/h2n/n.png" -o c.png --y dx --encoding oct16 --threads 2
run convert_bc5 convert "$work/old/h2n/n.png" -o c.dds --format bc5 --threads 2
run mips_box mips "$work/old/h2n/n.png" -o box.exr --method box --threads 2
run mips_vmf mips "$work/old/h2n/n.png" -o vmf.png --method vmf --lobes 2 --roughness r.png --threads 2
run render_pom render --mesh $in/low.obj --normal "$work/old/h2n/n.png" --height $in/height.png \
    -t pom --size 160x120 -o pom.png --threads 2
run render_bump render --mesh $in/low.obj --height $in/height.png -t bump --size 160x120 -o b.png

status=0 count=0
while IFS= read -r -d '' file; do
    rel=${file#"$work/old/"}
    case $rel in */stdout.txt | */stderr.txt) continue ;; esac
    count=$((count + 1))
    if [[ $rel == *.exr ]]; then
        # Builds before 2026-12-16 stamped EXR headers with the time of writing: compare
        # the pixels exactly and the header less that stamp.
        same=1
        idiff -q -fail 0 -failpercent 0 "$file" "$work/new/$rel" > /dev/null 2>&1 || same=0
        diff <(iinfo -v -a "$file" | grep -v DateTime | tail -n +2) \
            <(iinfo -v -a "$work/new/$rel" | grep -v DateTime | tail -n +2) > /dev/null || same=0
        ((same)) || { echo "differs: $rel"; status=1; }
    elif ! cmp -s "$file" "$work/new/$rel"; then
        echo "differs: $rel"; status=1
    fi
done < <(find "$work/old" -type f -print0 | sort -z)
new_count=$(find "$work/new" -type f ! -name stdout.txt ! -name stderr.txt | wc -l)
[[ $new_count == "$count" ]] || { echo "the builds wrote $count and $new_count files"; status=1; }
((status)) || echo "$count outputs byte-identical ($work)"

for ((i = 0; i < ${TIMES:-0}; i++)); do
    for side in old new; do
        exe=$old; [[ $side == new ]] && exe=$new
        TIMEFORMAT="$side: %R s wall, %U + %S s CPU"
        time "$exe" bake --high "$in/high.obj" --low "$in/low.obj" --size 2048 --extrude 0.05 \
            --map normal --map ao --ao-rays 4 -o "$work/time_$side.png" -q > /dev/null
    done
done
exit $status
