#!/usr/bin/env bash
# BC1, BC3 and BC6H end to end: `meso convert` writes a colour PNG with alpha as BC1 (alpha cut
# at 0.5) and BC3 (and BC7 and ASTC, which store it as they store no normal map), an OpenEXR as
# BC6H (unsigned and signed), in DDS and KTX2; `meso info` reports
# them; ktx-parse reads the KTX2 files with the Khronos format numbers; `meso bake --format bc1`
# writes the base colour as sRGB BC1; render takes a BC6H file; bad input gives one clear line.
set -uo pipefail
meso="${MESO_EXE:?}"
src="${MESO_SOURCE_DIR:?}"
reference="$src/tests/reference"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
run() { "$@" 2>"$out/err" >"$out/stdout" || fail "$* ($(cat "$out/err"))"; }
json() { "$meso" info --json "$1" | python3 -c "import json,sys; j=json.load(sys.stdin); print($2)"; }

oiiotool --pattern fill:topleft=1,0,0,1:topright=0,1,0,0.2:bottomleft=0,0,1,1:bottomright=1,1,0,0.7 \
    64x64 4 -d uint8 -o "$out/rgba.png" >/dev/null 2>&1 || fail "oiiotool rgba"
oiiotool --pattern fill:top=0.01,0.2,3:bottom=200,40,0.5 64x32 3 -d float -o "$out/hdr.exr" \
    >/dev/null 2>&1 || fail "oiiotool exr"
for ext in dds ktx2; do
    for f in bc1 bc3; do
        run "$meso" convert "$out/rgba.png" -o "$out/c_$f.$ext" --format $f
        [[ "$(json "$out/c_$f.$ext" "j['block_format'], j['channels']")" == "$f 4" ]] ||
            fail "convert --format $f .$ext: $(json "$out/c_$f.$ext" j)"
    done
    run "$meso" convert "$out/hdr.exr" -o "$out/h.$ext" --format bc6h
    run "$meso" convert "$out/hdr.exr" -o "$out/hs.$ext" --format bc6h_sf
    [[ "$(json "$out/h.$ext" "j['block_format'], j['channels']")" == "bc6h 3" ]] ||
        fail "convert --format bc6h .$ext: $(json "$out/h.$ext" j)"
done
# bc7 and ASTC store a map that is not a normal map the same way: RGBA, alpha kept (ASTC's
# normal layouts would keep x and y only), zstd where asked.
run "$meso" convert "$out/rgba.png" -o "$out/c_bc7.ktx2" --format bc7 --bc7-quality fast
run "$meso" convert "$out/rgba.png" -o "$out/c_astc.ktx2" --format astc6x6 --zstd 3
for f in bc7 astc; do
    python3 - "$("$meso" info --json "$out/c_$f.ktx2")" <<'PY' || fail "convert --format $f of a colour map: $(json "$out/c_$f.ktx2" j)"
import json, sys
j = json.loads(sys.argv[1])
assert j["channels"] == 4 and j["metadata"]["map"] == "texture", j
assert abs(j["range"][3][0] - 0.2) < 0.05 and j["range"][3][1] > 0.95, j["range"]  # alpha
assert j["range"][2][1] > 0.9, j["range"]  # blue: the bottom-left corner
PY
done
[[ "$(json "$out/c_astc.ktx2" "j.get('supercompression')")" == "zstd" ]] || fail "astc --zstd: $(json "$out/c_astc.ktx2" j)"
# A colour map whose texels happen to be unit vectors looks like a normal map: --content texture
# stores it as texels all the same, as it stores a grey map as bc4.
oiiotool --pattern checker:width=8:height=8:color1=0.1,0.5,0.8:color2=0.5,0.5,1 32x32 3 -d uint8 \
    -o "$out/unit.png" >/dev/null 2>&1 || fail "oiiotool checker"
run "$meso" convert "$out/unit.png" -o "$out/u_auto.ktx2" --format astc4x4
run "$meso" convert "$out/unit.png" -o "$out/u_tex.ktx2" --format astc4x4 --content texture
[[ "$(json "$out/u_auto.ktx2" "j['metadata'].get('map'), j['channels']")" == "normal 3" ]] ||
    fail "astc of a unit-vector map under auto: $(json "$out/u_auto.ktx2" j)"
[[ "$(json "$out/u_tex.ktx2" "j['metadata'].get('map'), j['channels']")" == "texture 4" ]] ||
    fail "astc --content texture: $(json "$out/u_tex.ktx2" j)"
oiiotool --pattern fill:top=0.2:bottom=0.9 32x32 1 -d uint8 -o "$out/grey.png" >/dev/null 2>&1 ||
    fail "oiiotool grey"
run "$meso" convert "$out/grey.png" -o "$out/g.dds" --format bc4 --content texture
[[ "$(json "$out/g.dds" "j['block_format'], j['channels']")" == "bc4 1" ]] ||
    fail "bc4 of a grey map: $(json "$out/g.dds" j)"
# BC1's cut-out alpha reaches 0 and 1 only (0.2 and 0.7 corners either side of the cut); BC3
# keeps the gradient's ends near 0.2 and 1. HDR values come back near the source's 0.01 .. 200.
"$meso" info "$out/c_bc1.dds" | grep -qF "A range     0.0000 .. 1.0000" || fail "bc1 alpha range: $("$meso" info "$out/c_bc1.dds")"
"$meso" info "$out/h.dds" | grep -qF "bit depth   16 (float)" || fail "bc6h is not reported as float"
python3 - "$("$meso" info --json "$out/c_bc3.dds")" "$("$meso" info --json "$out/h.ktx2")" <<'PY' ||
import json, sys
bc3, hdr = json.loads(sys.argv[1])["range"], json.loads(sys.argv[2])["range"]
assert abs(bc3[3][0] - 0.2) < 0.03 and bc3[3][1] > 0.97, bc3
assert abs(hdr[0][0] / 0.01 - 1) < 0.1 and abs(hdr[0][1] / 200 - 1) < 0.1, hdr
assert abs(hdr[2][0] / 0.5 - 1) < 0.1 and abs(hdr[2][1] / 3 - 1) < 0.1, hdr
PY
    fail "meso info --json"

# ktx-parse reads every KTX2 file with its Vulkan format and colour model.
check() { # check FILE VKFORMAT MODEL
    node "$reference/ktx2_check.js" "$1" >"$out/ktx" || fail "ktx-parse on $1: $(cat "$out/ktx")"
    python3 - "$out/ktx" "$2" "$3" <<'PY' || fail "ktx-parse fields of $1: $(cat "$out/ktx")"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["vkFormat"] == int(sys.argv[2]), j["vkFormat"]
assert j["colorModel"] == int(sys.argv[3]), j["colorModel"]
assert j["texelBlockDimension"] == [3, 3, 0, 0], j["texelBlockDimension"]
PY
}
check "$out/c_bc1.ktx2" 133 128
check "$out/c_bc3.ktx2" 137 130
check "$out/h.ktx2" 143 133
check "$out/hs.ktx2" 144 133

# The base-colour bake as sRGB BC1 (DXGI 72 at byte 128 of the DX10 header).
sphere="$src/data/sample/sphere.obj"
cp "$out/rgba.png" "$out/tex.png"
{ echo "mtllib high.mtl"; echo "usemtl m"; cat "$sphere"; } >"$out/high.obj"
printf 'newmtl m\nKd 1 1 1\nmap_Kd tex.png\n' >"$out/high.mtl"
run "$meso" bake --high "$out/high.obj" --low "$sphere" -o "$out/base.dds" --map base-color \
    --format bc1 --size 64 --extrude 0.05 --quiet
base=$(ls "$out"/base*.dds | head -1)
[[ "$(python3 -c "import struct,sys; print(struct.unpack_from('<I', open(sys.argv[1],'rb').read(), 128)[0])" "$base")" == 72 ]] ||
    fail "bake --format bc1 base colour is not BC1_UNORM_SRGB"

# render takes a BC6H map (decoded: its blocks cannot be flipped for the upload).
run "$meso" render --mesh "$sphere" --albedo "$out/h.dds" -t phong --size 64x64 -o "$out/r.png"
[[ -s "$out/r.png" ]] || fail "render wrote nothing"

# Bad input: one line, exit 2, nothing written.
"$meso" convert "$out/hdr.exr" -o "$out/x.png" --format bc6h 2>"$out/err" >/dev/null
[[ $? -eq 2 ]] && grep -qF "needs a .dds or .ktx2 output" "$out/err" && [[ ! -e "$out/x.png" ]] &&
    [[ $(wc -l <"$out/err") -eq 1 ]] || fail "bc6h to .png: $(cat "$out/err")"
"$meso" convert "$out/rgba.png" -o "$out/z.dds" --format bc5 --content texture 2>"$out/err" >/dev/null
[[ $? -eq 2 ]] && grep -qF "needs a bc4, bc7 or astc*" "$out/err" && [[ ! -e "$out/z.dds" ]] &&
    [[ $(wc -l <"$out/err") -eq 1 ]] || fail "bc5 --content texture: $(cat "$out/err")"
"$meso" convert "$out/rgba.png" -o "$out/y.dds" --format bc1 --y dx 2>"$out/err" >/dev/null
[[ $? -eq 2 ]] && grep -qF "apply to normal maps" "$out/err" && [[ ! -e "$out/y.dds" ]] ||
    fail "bc1 with --y: $(cat "$out/err")"
echo "ok"
