#!/usr/bin/env bash
# meso bench inverse-displacement on a tiny configuration (one map, one view, two techniques):
# the table's numbers are sane (pom@64 finds the thin spikes far closer than pom@4 and parallax,
# fetch counts rise with the budget), --docs writes the section and the grid, bad names and missing
# files give one clear line and the documented exit code.
set -uo pipefail
meso="${MESO_EXE:?}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

mkdir -p "$out/root/docs"
printf '# Performance\n\n## Other\n\nkept\n' >"$out/root/docs/PERFORMANCE.md"
"$meso" bench inverse-displacement --size 48 --map spikes --view grazing \
    --technique parallax,pom --steps 4,64 --frames 1 --docs "$out/root" \
    >"$out/table" 2>"$out/err" || fail "bench failed: $(cat "$out/err")"
cat "$out/table"

# Columns: label, texel, depth, rmse, silhouette, fetches/pixel, /pom64, ms, /pom64.
field() { awk -v row="$1" -v col="$2" '$1 == row { print $col }' "$out/table"; }
parallax=$(field parallax 2) pom4=$(field pom@4 2) pom64=$(field pom@64 2)
[[ -n "$parallax" && -n "$pom4" && -n "$pom64" ]] || fail "rows missing"
awk -v a="$pom64" -v b="$parallax" 'BEGIN { exit !(a < 0.5 && a < 0.5 * b) }' ||
    fail "pom@64 texel error $pom64 should be under 0.5 and half of parallax's $parallax"
awk -v a="$pom64" -v b="$pom4" 'BEGIN { exit !(a < 0.5 * b) }' ||
    fail "pom@64 ($pom64) should halve pom@4's error ($pom4)"
for row in parallax pom@4 pom@64; do
    fetches=$(field "$row" 6)
    awk -v f="$fetches" 'BEGIN { exit !(f >= 1) }' || fail "$row fetches/pixel '$fetches'"
done
# pom@64 marches more than pom@4, which marches more than parallax's single fetch.
awk -v a="$(field parallax 6)" -v b="$(field pom@4 6)" -v c="$(field pom@64 6)" \
    'BEGIN { exit !(a < b && b < c) }' || fail "fetch counts should rise with the budget"
grep -q "^- \`pom\` reaches a mean error under 0.5 texel at" "$out/table" ||
    fail "no budget statement"

doc="$out/root/docs/PERFORMANCE.md"
grep -q '^## Inverse displacement$' "$doc" || fail "no section written"
grep -q '^| pom@64 | ' "$doc" || fail "no pom@64 row in the docs"
grep -q '^kept$' "$doc" || fail "the other section was lost"
grep -qF 'meso bench inverse-displacement --docs . --size 48' "$doc" || fail "no command line"
[[ -s "$out/root/docs/images/inverse_displacement_gpu_grid.png" ]] || fail "no grid image"

# Bad input: one line, the documented exit code.
"$meso" bench inverse-displacement --technique pomm 2>"$out/err" >/dev/null
rc=$?
[[ $rc -eq 2 ]] || fail "exit $rc for an unknown technique"
grep -qF "error: unknown technique 'pomm'" "$out/err" || fail "message: $(cat "$out/err")"
grep -qF "did you mean 'pom'?" "$out/err" || fail "no suggestion: $(cat "$out/err")"
"$meso" bench inverse-displacement --height "$out/missing.png" 2>"$out/err" >/dev/null
rc=$?
[[ $rc -eq 3 ]] || fail "exit $rc for a missing height map"
grep -q "^error: .*missing.png" "$out/err" || fail "message: $(cat "$out/err")"
[[ $(wc -l <"$out/err") -eq 1 ]] || fail "more than one line: $(cat "$out/err")"
"$meso" bench inverse-displacement --steps 0 2>"$out/err" >/dev/null
[[ $? -eq 2 ]] || fail "--steps 0 should be a usage error"
echo ok
