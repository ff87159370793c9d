#!/usr/bin/env bash
# Runs one fuzz target for a while and prints its figures.
# Usage: tests/fuzz/run.sh TARGET SECONDS [libFuzzer options...]
#   TARGET: obj, mtl, ply, stl, gltf, png, textures, images, assimp, job or scene
#   (tests/fuzz/fuzz_TARGET.cpp), or assimp-inprocess: fuzz_assimp with Assimp in the fuzzer's
#   own process (no fork per run) under libFuzzer's -fork=1, which restarts after each crash.
# Builds build-fuzz/ with clang (ASan + UBSan + libFuzzer) if needed. The corpus grows in
# build-fuzz/corpus/TARGET (seeded from tests/fuzz/seeds/TARGET); a crash or hang is saved as
# build-fuzz/artifacts/TARGET-crash-* / -timeout-*: keep it in tests/fuzz/regressions/TARGET once
# it is fixed. Prints "TARGET executions E crashes C hangs H seconds S" as its last line and exits
# non-zero if it found a crash or a hang.
# assimp-inprocess and images fuzz a library that meso runs in a process of its own (Assimp in a
# forked child, the image codecs in meso-image-reader), under -fork=1 with crashes ignored. They
# count only crashes and hangs whose stack reaches meso's code before the library's as meso's;
# those inside the library are counted apart, after checking that each one, read as meso reads
# it (through its child; for images, build/'s meso-image-reader), leaves meso running.
set -euo pipefail
cd "$(dirname "$0")/../.."
TARGET=${1:?usage: tests/fuzz/run.sh TARGET SECONDS}
SECONDS_TO_RUN=${2:?usage: tests/fuzz/run.sh TARGET SECONDS}
shift 2
BINARY=$TARGET
MODE=()
ENVIRONMENT=()
# The two targets that fuzz a library meso contains in a process of its own: its crashes and
# hangs are that library's, counted apart once meso, reading the input in its child, survives.
# LIBRARY matches a frame of that library in a report; REPLAY is how meso reads the input.
if [[ $TARGET == assimp-inprocess ]]; then
  BINARY=assimp
  ENVIRONMENT=(MESO_FUZZ_IN_PROCESS=1)
  LIBRARY_NAME=assimp LIBRARY='libassimp'
  REPLAY=()
elif [[ $TARGET == images ]]; then
  LIBRARY_NAME=codec
  LIBRARY='lib(tiff|OpenEXR|OpenEXRCore|Iex|IlmThread|Imath|OpenImageIO|OpenImageIO_Util|jpeg|z|deflate|jbig|lzma|zstd|Lerc|webp|png16)[-.0-9_]*[.]so'
  READER=$PWD/build/lib/meso/meso-image-reader
  [[ -f build/build.ninja ]] || { echo "images: build meso first (./setup.sh): build/ is missing" >&2; exit 1; }
  # The replay's reader must be this tree's.
  cmake --build build --target meso-image-reader >/dev/null || exit 1
  REPLAY=(MESO_IMAGE_READER="$READER")
fi
[[ -n ${LIBRARY:-} ]] && MODE=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
tests/fuzz/build.sh "fuzz_$BINARY"
CORPUS=build-fuzz/corpus/$BINARY
ARTIFACTS=build-fuzz/artifacts
mkdir -p "$CORPUS" "$ARTIFACTS" build-fuzz/work
cp -n tests/fuzz/seeds/"$BINARY"/* "$CORPUS"/ 2>/dev/null || true
LOG=build-fuzz/$TARGET.log
# The seeds and regression inputs run first (a regression that crashes again fails at once),
# as meso reads them (for assimp, in its forked child).
regressions=()
[[ -d tests/fuzz/regressions/$BINARY ]] && regressions=(tests/fuzz/regressions/"$BINARY"/*)
if ((${#regressions[@]})); then
  (cd build-fuzz/work && ASAN_OPTIONS=detect_leaks=0 ../fuzz_"$BINARY" "${regressions[@]/#/../../}" >/dev/null 2>&1) \
    || { echo "$TARGET: a regression input fails again (run build-fuzz/fuzz_$BINARY on tests/fuzz/regressions/$BINARY)"; exit 1; }
fi
status=0
touch build-fuzz/work/$TARGET.start
# detect_leaks=0: the readers' errors are values, but third-party parsers keep caches.
(cd build-fuzz/work && env -u MESO_IMAGE_READER "${ENVIRONMENT[@]}" ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 \
  ../fuzz_"$BINARY" -max_total_time="$SECONDS_TO_RUN" -timeout=10 -rss_limit_mb=2560 \
  -max_len=65536 -print_final_stats=1 -artifact_prefix="../artifacts/$TARGET-" "${MODE[@]}" "$@" \
  "../corpus/$BINARY" >"../$TARGET.log" 2>&1) || status=$?
# Only what this run saved counts.
new=$(find "$ARTIFACTS" -newer "build-fuzz/work/$TARGET.start" -type f -name "$TARGET-*" -printf '%f\n')
if ((${#MODE[@]} == 0)); then
  executions=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$LOG" | grep -o '[0-9]*$' | tail -1)
  crashes=$(grep -c "^$TARGET-\(crash\|leak\|oom\)-" <<<"$new" || true)
  hangs=$(grep -c "^$TARGET-\(timeout\|slow-unit\)-" <<<"$new" || true)
  echo "$TARGET executions ${executions:-0} crashes $crashes hangs $hangs seconds $SECONDS_TO_RUN"
else
  # -fork=1 sums the jobs' runs on lines "#RUNS: cov: ...".
  executions=$(grep -o '^#[0-9]*:' "$LOG" | tr -dc '0-9\n' | tail -1)
  crashes=0 hangs=0 libraryCrashes=0 libraryHangs=0 survived=1
  saved=()
  for artifact in $new; do [[ $artifact == $TARGET-slow-unit-* ]] || saved+=("../artifacts/$artifact"); done
  # Meso must survive every one as it reads it: the library in a child, which may crash or hang.
  if ((${#saved[@]})); then
    (cd build-fuzz/work && env "${REPLAY[@]}" ASAN_OPTIONS=detect_leaks=0 ../fuzz_"$BINARY" "${saved[@]}" >/dev/null 2>&1) \
      || { echo "$TARGET: meso itself fails on one of the saved inputs (run build-fuzz/fuzz_$BINARY on them)" >&2; survived=0; }
  fi
  for artifact in $new; do
    [[ $artifact == $TARGET-slow-unit-* ]] && continue
    # Whose crash: the first frame of the report that is the library's or meso's (a hang's
    # report is the stack it hung in).
    owner=$(cd build-fuzz/work && env -u MESO_IMAGE_READER "${ENVIRONMENT[@]}" ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 \
      timeout 60 ../fuzz_"$BINARY" -timeout=10 -rss_limit_mb=2560 "../artifacts/$artifact" 2>&1 \
      | grep -m1 -o -E "$LIBRARY|/src/meso[^ ]*" || true)
    if [[ -n $owner && $owner != */src/meso* ]]; then
      [[ $artifact == $TARGET-timeout-* ]] && libraryHangs=$((libraryHangs + 1)) || libraryCrashes=$((libraryCrashes + 1))
    else
      [[ $artifact == $TARGET-timeout-* ]] && hangs=$((hangs + 1)) || crashes=$((crashes + 1))
      if [[ -n $owner ]]; then
        echo "$TARGET: $ARTIFACTS/$artifact fails in meso's code ($owner)" >&2
      else
        echo "$TARGET: $ARTIFACTS/$artifact shows no stack on a rerun alone: see by hand whose it is" >&2
      fi
    fi
  done
  echo "$TARGET $LIBRARY_NAME-crashes $libraryCrashes $LIBRARY_NAME-hangs $libraryHangs (meso survives each in its child)"
  echo "$TARGET executions ${executions:-0} crashes $crashes hangs $hangs seconds $SECONDS_TO_RUN"
  # libFuzzer's own status is non-zero whenever a job crashed, which is the library's here.
  status=$((survived ? 0 : 1))
fi
if ((status != 0 || crashes > 0 || hangs > 0)); then
  echo "$TARGET: see $LOG and $ARTIFACTS/" >&2
  tail -30 "$LOG" >&2
  exit 1
fi
