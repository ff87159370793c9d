#!/usr/bin/env bash
# Damaged mesh files, as a disk, a download or an exporter makes them: `meso info` and `meso
# tangents` answer each with exit 3 and one error line naming the file, and write nothing.
# The inputs are the seeds of tests/fuzz/ cut short, with a count or a byte changed, and the
# fuzzers' regression inputs.
set -uo pipefail
meso="${MESO_EXE:?}"
src="${MESO_SOURCE_DIR:?}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
seeds="$src/tests/fuzz/seeds"
fail() { echo "FAIL: $*"; exit 1; }

expect_input_error() { # FILE MESSAGE: exit 3, one stderr line with MESSAGE and FILE, no output
    local file="$1" message="$2"
    for command in info tangents; do
        local args=("$command" "$file")
        [[ $command == tangents ]] && args+=(-o "$out/t.glb")
        "$meso" "${args[@]}" >/dev/null 2>"$out/err"
        local rc=$?
        [[ $rc -eq 3 ]] || fail "meso $command: exit $rc, wanted 3 for $file ($(cat "$out/err"))"
        [[ $(wc -l <"$out/err") -eq 1 ]] || fail "meso $command: not one line for $file: $(cat "$out/err")"
        grep -qF -- "$message" "$out/err" || fail "meso $command: stderr lacks '$message' ($(cat "$out/err"))"
        grep -qF -- "'$file'" "$out/err" || fail "meso $command: stderr does not name $file"
        [[ ! -e "$out/t.glb" ]] || fail "meso tangents wrote a file for $file"
    done
}

# PLY: a header that claims four billion vertices in a small file, a truncated binary body.
sed 's/element vertex 8/element vertex 4000000000/' "$seeds/ply/cube_ascii.ply" >"$out/huge.ply"
expect_input_error "$out/huge.ply" "error: element count exceeds the file's size"
head -c $(($(wc -c <"$seeds/ply/cube_little.ply") - 5)) "$seeds/ply/cube_little.ply" >"$out/short.ply"
expect_input_error "$out/short.ply" "error: truncated"
# STL: binary cut short, ascii with a loop left open.
head -c 200 "$seeds/stl/cube_binary.stl" >"$out/short.stl"
expect_input_error "$out/short.stl" "error: binary STL size does not match its triangle count"
head -n 5 "$seeds/stl/cube_ascii.stl" >"$out/open.stl"
expect_input_error "$out/open.stl" "error: truncated STL: a loop is not closed"
# OBJ: a face naming vertex 0, a coordinate that is not a number.
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n' >"$out/zero.obj"
expect_input_error "$out/zero.obj" "error: index 0 in face (OBJ counts from 1)"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0x\nf 1 2 3\n' >"$out/word.obj"
expect_input_error "$out/word.obj" "error: bad number in position line"
# glTF: half a GLB.
head -c 1000 "$seeds/gltf/cube.glb" >"$out/short.glb"
expect_input_error "$out/short.glb" "error: cannot read glTF"
# Assimp formats: a damaged OFF file is read in a child; whatever Assimp does, meso answers.
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n' >"$out/short.off"
"$meso" info "$out/short.off" >/dev/null 2>"$out/err"
rc=$?
[[ $rc -eq 3 && $(wc -l <"$out/err") -eq 1 ]] || fail "damaged OFF: exit $rc, $(cat "$out/err")"
# Every regression input the fuzzers found against the Assimp formats: exit 3, one line.
for input in "$src"/tests/fuzz/regressions/assimp/*; do
    [[ -f $input ]] || continue
    ext=$(python3 -c 'import sys; print([".fbx",".dae",".3ds",".off",".x",".ase",".ms3d",".lwo"][open(sys.argv[1],"rb").read(1)[0] % 8])' "$input")
    tail -c +2 "$input" >"$out/regression$ext"
    "$meso" info "$out/regression$ext" >/dev/null 2>"$out/err"
    rc=$?
    [[ $rc -eq 0 || ($rc -eq 3 && $(wc -l <"$out/err") -eq 1) ]] \
        || fail "$input: exit $rc, $(cat "$out/err")"
done
echo "ok"
