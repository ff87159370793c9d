#!/usr/bin/env bash
# Runs one fuzz target for a while and prints its figures.
# Usage: tests/fuzz/run.sh TARGET SECONDS [libFuzzer options...]
#   TARGET: obj, mtl, ply, stl, gltf, png, textures, assimp, job or scene (tests/fuzz/fuzz_TARGET.cpp)
# Builds build-fuzz/ with clang (ASan + UBSan + libFuzzer) if needed. The corpus grows in
# build-fuzz/corpus/TARGET (seeded from tests/fuzz/seeds/TARGET); a crash or hang is saved as
# build-fuzz/artifacts/TARGET-crash-* / -timeout-*: keep it in tests/fuzz/regressions/TARGET once
# it is fixed. Prints "TARGET executions E crashes C hangs H seconds S" as its last line and exits
# non-zero if it found a crash or a hang.
set -euo pipefail
cd "$(dirname "$0")/../.."
TARGET=${1:?usage: tests/fuzz/run.sh TARGET SECONDS}
SECONDS_TO_RUN=${2:?usage: tests/fuzz/run.sh TARGET SECONDS}
shift 2
tests/fuzz/build.sh "fuzz_$TARGET"
CORPUS=build-fuzz/corpus/$TARGET
ARTIFACTS=build-fuzz/artifacts
mkdir -p "$CORPUS" "$ARTIFACTS" build-fuzz/work
cp -n tests/fuzz/seeds/"$TARGET"/* "$CORPUS"/ 2>/dev/null || true
LOG=build-fuzz/$TARGET.log
# The seeds and regression inputs run first (a regression that crashes again fails at once).
regressions=()
[[ -d tests/fuzz/regressions/$TARGET ]] && regressions=(tests/fuzz/regressions/"$TARGET"/*)
if ((${#regressions[@]})); then
  (cd build-fuzz/work && ASAN_OPTIONS=detect_leaks=0 ../fuzz_"$TARGET" "${regressions[@]/#/../../}" >/dev/null 2>&1) \
    || { echo "$TARGET: a regression input fails again (run build-fuzz/fuzz_$TARGET on tests/fuzz/regressions/$TARGET)"; exit 1; }
fi
status=0
touch build-fuzz/work/$TARGET.start
# detect_leaks=0: the readers' errors are values, but third-party parsers keep caches.
(cd build-fuzz/work && ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 \
  ../fuzz_"$TARGET" -max_total_time="$SECONDS_TO_RUN" -timeout=10 -rss_limit_mb=2560 \
  -max_len=65536 -print_final_stats=1 -artifact_prefix="../artifacts/$TARGET-" "$@" "../corpus/$TARGET" \
  >"../$TARGET.log" 2>&1) || status=$?
executions=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$LOG" | grep -o '[0-9]*$' | tail -1)
# Only what this run saved counts.
new=$(find "$ARTIFACTS" -newer "build-fuzz/work/$TARGET.start" -type f -printf '%f\n')
crashes=$(grep -c "^$TARGET-\(crash\|leak\|oom\)-" <<<"$new" || true)
hangs=$(grep -c "^$TARGET-\(timeout\|slow-unit\)-" <<<"$new" || true)
echo "$TARGET executions ${executions:-0} crashes $crashes hangs $hangs seconds $SECONDS_TO_RUN"
if ((status != 0 || crashes > 0 || hangs > 0)); then
  echo "$TARGET: see $LOG and $ARTIFACTS/" >&2
  tail -30 "$LOG" >&2
  exit 1
fi
