#!/usr/bin/env bash
# Runs one fuzz target for long:  scripts/fuzz.sh NAME SECONDS
# NAME: image session plan scene votes viewer_script kiosk_script calibration (tests/fuzz/).
# Uses build-asan/ (scripts/sanitize.sh asan configures it: clang-14, ASan+UBSan).
# New interesting inputs collect in build-asan/tests/fuzz/work/NAME (copy the
# small useful ones to the corpus); a crash is written to
# build-asan/tests/fuzz/artifacts/NAME-crash-*: fix it and commit the input to
# tests/fuzz/corpus/NAME/ as a regression input.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -ne 2 ]; then
  echo "usage: scripts/fuzz.sh NAME SECONDS   (NAME: $(ls tests/fuzz/corpus | tr '\n' ' '))" >&2
  exit 2
fi
name=$1 seconds=$2
[ -d "tests/fuzz/corpus/$name" ] || { echo "fuzz.sh: no target '$name' (tests/fuzz/corpus/)" >&2; exit 2; }
if [ ! -f build-asan/CMakeCache.txt ]; then
  echo "fuzz.sh: configure build-asan first: scripts/sanitize.sh asan" >&2
  exit 2
fi
cmake --build build-asan -j "$(nproc)" --target "fuzz_$name"
out=build-asan/tests/fuzz
mkdir -p "$out/work/$name" "$out/artifacts"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
exec nice -n 10 "$out/fuzz_$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$out/artifacts/$name-" "$out/work/$name" "tests/fuzz/corpus/$name"
