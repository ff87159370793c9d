#!/usr/bin/env bash
# The fuzzing smoke run: every target for SECONDS (default 20) from its seed corpus, after its
# regression inputs. Part of CI through ./test.sh --fuzz. Prints one line of figures per target.
# Usage: tests/fuzz/smoke.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/../.."
SECONDS_EACH=${1:-20}
tests/fuzz/build.sh
failed=0
for source in tests/fuzz/fuzz_*.cpp; do
  target=$(basename "$source" .cpp)
  target=${target#fuzz_}
  tests/fuzz/run.sh "$target" "$SECONDS_EACH" || failed=1
done
exit $failed
