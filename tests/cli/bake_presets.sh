#!/usr/bin/env bash
# A bake that ends as an engine's material: --preset unreal and --preset gltf on a high mesh
# whose MTL materials give base colour, roughness, metallic and emission. Every file the preset
# names is read back: channels, colour space, the green convention (Unreal's DirectX green is
# glTF's OpenGL green turned over), the packed ORM against the materials' values, the glTF
# against the Khronos validator. Bad input (an unknown preset, a pack of an unknown map) gives
# one line, exit 2 and no file; a high without materials bakes its factors with a warning.
set -uo pipefail
meso="${MESO_EXE:?}"
src="${MESO_SOURCE_DIR:?}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
run() { "$@" 2>"$out/err" >"$out/stdout" || fail "$* ($(cat "$out/err"))"; }
low="$src/data/sample/sphere.obj"

# The high: the sample sphere 1% larger, its upper half "metal", its lower half "glow".
python3 - "$low" "$out" <<'PY'
import sys
src, out = sys.argv[1], sys.argv[2]
lines = open(src).read().splitlines()
vs, head, faces = [], ["mtllib high.mtl"], []
for l in lines:
    if l.startswith("v "):
        x, y, z = map(float, l.split()[1:4]); vs.append(y)
        head.append(f"v {1.01 * x} {1.01 * y} {1.01 * z}")
    elif l.startswith(("vt ", "vn ")):
        head.append(l)
    elif l.startswith("f "):
        faces.append(l)
def centre_y(f):
    idx = [int(p.split("/")[0]) - 1 for p in f.split()[1:]]
    return sum(vs[i] for i in idx) / len(idx)
top = [f for f in faces if centre_y(f) > 0]
bottom = [f for f in faces if centre_y(f) <= 0]
open(out + "/high.obj", "w").write("\n".join(head + ["usemtl metal"] + top + ["usemtl glow"] + bottom) + "\n")
open(out + "/high.mtl", "w").write("newmtl metal\nKd 0.8 0.6 0.2\nPr 0.3\nPm 1\n"
                                   "newmtl glow\nKd 0.1 0.1 0.1\nNs 250\nKe 1 0.5 0\nd 0.5\n")
PY
mkdir -p "$out/unreal" "$out/gltf"
run "$meso" bake --high "$out/high.obj" --low "$low" -o "$out/unreal/crate.png" --size 128 --preset unreal
run "$meso" bake --high "$out/high.obj" --low "$low" -o "$out/gltf/crate.png" --size 128 --preset gltf
[[ $(ls "$out/unreal" | tr '\n' ' ') == "T_crate_BC.png T_crate_E.png T_crate_N.png T_crate_ORM.png " ]] ||
    fail "unreal files: $(ls "$out/unreal")"
[[ $(ls "$out/gltf" | tr '\n' ' ') == "crate.gltf crate_baseColor.png crate_emissive.png crate_normal.png crate_occlusionRoughnessMetallic.png " ]] ||
    fail "gltf files: $(ls "$out/gltf")"

# Channels and colour space of each file.
info() { oiiotool --info -v "$1" | python3 -c "
import sys, re
t = sys.stdin.read()
ch = re.search(r'channel list: (.*)', t).group(1).replace(' ', '')
cs = re.search(r'oiio:ColorSpace: \"(\w+)\"', t)
print(ch, cs.group(1) if cs else '-')"; }
for spec in "unreal/T_crate_BC.png R,G,B sRGB" "unreal/T_crate_N.png R,G,B linear" \
            "unreal/T_crate_ORM.png R,G,B linear" "unreal/T_crate_E.png R,G,B sRGB" \
            "gltf/crate_baseColor.png R,G,B,A sRGB" "gltf/crate_occlusionRoughnessMetallic.png R,G,B linear"; do
    set -- $spec
    [[ $(info "$out/$1") == "$2 $3" ]] || fail "$1: $(info "$out/$1"), not $2 $3"
done

# Pixel values, by a Python check over oiiotool's dump of both presets' files.
dump() { oiiotool --iconfig oiio:UnassociatedAlpha 1 --dumpdata "$1" | python3 -c "
import sys, re, json
print(json.dumps([[int(v) for v in m.group(1).split()] for m in re.finditer(r'Pixel \(\d+, \d+\): ([\d ]+) \(', sys.stdin.read())]))"; }
for f in unreal/T_crate_N unreal/T_crate_ORM unreal/T_crate_BC gltf/crate_normal gltf/crate_occlusionRoughnessMetallic gltf/crate_baseColor; do
    dump "$out/$f.png" >"$out/$(basename $f).json"
done
python3 - "$out" <<'PY' || fail "pixel checks"
import json, sys
o = sys.argv[1]
load = lambda n: json.load(open(f"{o}/{n}.json"))
dx, gl = load("T_crate_N"), load("crate_normal")
assert len(dx) == len(gl) == 128 * 128
# Unreal's green is glTF's turned over (8-bit dither: within one code); red and blue agree.
assert max(abs(a[1] - (255 - b[1])) for a, b in zip(dx, gl)) <= 1, "green"
assert max(abs(a[0] - b[0]) + abs(a[2] - b[2]) for a, b in zip(dx, gl)) <= 2, "red, blue"
orm = load("T_crate_ORM")
assert orm == load("crate_occlusionRoughnessMetallic"), "the same ORM for both engines"
# Roughness 0.3 and metallic 1 on "metal"; 1 - sqrt(250 / 1000) = 0.5 and 0 on "glow"; the
# sphere is convex, so its traced occlusion is 1. Data is dithered to 8 bits: within a code.
for r, g, b in orm:
    assert (b == 255 and abs(g - 0.3 * 255) < 1) or (b == 0 and abs(g - 0.5 * 255) < 1), (g, b)
assert {b for r, g, b in orm} == {0, 255}
assert {r for r, g, b in orm} == {255}
# glTF's base colour carries opacity (d 0.5 on "glow") in alpha; Unreal's is RGB.
alphas = sorted({p[3] for p in load("crate_baseColor")})
assert alphas == [128, 255], alphas
bc = load("T_crate_BC")
assert sorted({tuple(p) for p in bc}) == sorted({tuple(p[:3]) for p in load("crate_baseColor")})
PY
node "$src/tests/reference/gltf_validate.js" "$out/gltf/crate.gltf" >"$out/validator" ||
    fail "validator: $(cat "$out/validator")"
python3 - "$out" <<'PY' || fail "glTF material: $(cat "$out/gltf/crate.gltf" | head -c 600)"
import json, sys
o = sys.argv[1]
v = json.load(open(f"{o}/validator"))
assert v["errors"] == 0 and v["warnings"] == 0, v
g = json.load(open(f"{o}/gltf/crate.gltf"))
m = g["materials"][0]
uri = lambda t: g["images"][g["textures"][t["index"]]["source"]]["uri"]
pbr = m["pbrMetallicRoughness"]
assert uri(pbr["baseColorTexture"]) == "crate_baseColor.png"
assert uri(pbr["metallicRoughnessTexture"]) == "crate_occlusionRoughnessMetallic.png"
assert uri(m["occlusionTexture"]) == "crate_occlusionRoughnessMetallic.png"
assert uri(m["normalTexture"]) == "crate_normal.png"
assert uri(m["emissiveTexture"]) == "crate_emissive.png"
assert m["alphaMode"] == "BLEND", m.get("alphaMode")
assert len(g["images"]) == 4, "one image per file"
PY

# A GLB's textures are read from memory: baking the base colour of a GLB the first bake wrote
# (its base-colour texture embedded, two colours from the high's materials) gives that texture
# back with TMPDIR a folder that does not exist (no scratch file can be written).
mkdir -p "$out/embed" "$out/rebake"
run "$meso" bake --high "$out/high.obj" --low "$low" -o "$out/embed/crate.png" --size 128 \
    --map base-color --map normal --gltf "$out/embed/crate.glb"
TMPDIR="$out/no-such-folder" run "$meso" bake --high "$out/embed/crate.glb" --low "$low" \
    -o "$out/rebake/crate.png" --size 128 --map base-color
grep -q "cannot read" "$out/err" && fail "a GLB texture was not read: $(cat "$out/err")"
python3 - "$out" <<'PY' || fail "the base colour baked from the GLB differs from its texture"
import re, subprocess, sys
o = sys.argv[1]
def rgb(path):
    text = subprocess.run(["oiiotool", "--dumpdata:empty=0", path], capture_output=True,
                          text=True, check=True).stdout
    return [[float(v) for v in m.group(1).split()[:3]]
            for m in re.finditer(r"Pixel \(\d+, \d+\): [\d ]+ \(([^)]*)\)", text)]
a, b = rgb(f"{o}/embed/crate_base-color.png"), rgb(f"{o}/rebake/crate.png")
assert len(a) == len(b) == 128 * 128, (len(a), len(b))
colours = {tuple(round(v, 1) for v in t) for t in a}
assert len(colours) >= 2, colours  # the texture is not one flat colour
mean = sum(abs(x - y) for s, t in zip(a, b) for x, y in zip(s, t)) / (3 * len(a))
assert mean < 0.02, mean
PY

# The preset replays from a saved job, byte for byte.
run "$meso" bake --high "$out/high.obj" --low "$low" -o "$out/unreal/crate.png" --size 128 \
    --preset unreal --save-job "$out/job.json"
mkdir -p "$out/replay"
sed 's|unreal/crate.png|replay/crate.png|' "$out/job.json" >"$out/replay.json"
grep -q '"preset": "unreal"' "$out/replay.json" || fail "the saved job lacks its preset"
run "$meso" bake --job "$out/replay.json"
for f in T_crate_BC T_crate_N T_crate_ORM T_crate_E; do
    cmp -s "$out/unreal/$f.png" "$out/replay/$f.png" || fail "$f differs when replayed"
done

# A batch manifest takes the preset as any other key, and makes the job's folder.
cat >"$out/manifest.json" <<JSON
{"jobs": [{"command": "bake", "high": "high.obj", "low": "$low", "output": "godot/crate.png",
           "size": 64, "preset": "godot"}]}
JSON
run "$meso" batch "$out/manifest.json"
for f in crate_albedo crate_normal crate_orm crate_emission; do
    [[ -f $out/godot/$f.png ]] || fail "batch: no $f.png ($(ls "$out/godot" 2>&1))"
done
[[ $(info "$out/godot/crate_albedo.png") == "R,G,B,A sRGB" ]] || fail "godot albedo"

# Bad input: one line, exit 2, nothing written.
mkdir -p "$out/bad"
bad() {
    "$meso" bake --high "$out/high.obj" --low "$low" -o "$out/bad/x.png" --size 64 "$@" 2>"$out/err"
    local rc=$?
    [[ $rc == 2 ]] || fail "$*: exit $rc"
    [[ $(wc -l <"$out/err") == 1 ]] || fail "$*: $(cat "$out/err")"
    grep -q "$expect" "$out/err" || fail "$*: '$(cat "$out/err")' lacks '$expect'"
    [[ -z $(ls "$out/bad") ]] || fail "$*: wrote $(ls "$out/bad")"
}
expect="frostbite" bad --preset frostbite
expect="'gloss' is not a map" bad --pack "orm=ao,gloss,metallic"
expect="NAME=R,G,B" bad --pack orm
expect="conflicts with --preset unity-urp" bad --preset unity-urp --y dx

# A high without materials: the factor (glTF's roughness 1) with a warning naming the map.
run "$meso" bake --high "$low" --low "$low" -o "$out/bad/r.png" --size 64 --map roughness
grep -q "no materials: its roughness map is one value" "$out/err" || fail "no warning: $(cat "$out/err")"
echo "presets: every file, convention and channel as the engines import them"
