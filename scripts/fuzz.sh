#!/usr/bin/env bash
# Runs one fuzz target for long:  scripts/fuzz.sh NAME SECONDS
# NAME: image session plan scene votes viewer_script kiosk_script calibration (tests/fuzz/).
# Uses build-asan/ (scripts/sanitize.sh asan configures it: clang-14, ASan+UBSan).
# New interesting inputs collect in build-asan/tests/fuzz/work/NAME (copy the
# small useful ones to the corpus); a crash is written to
# build-asan/tests/fuzz/artifacts/NAME-crash-*: fix it and commit the input to
# tests/fuzz/corpus/NAME/ as a regression input.
# The last line is one summary to collect (grep '^fuzz-result:'):
#   fuzz-result: target=NAME seconds=S execs=N exec_per_s=R new_units=U peak_rss_mb=M exit=E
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
export ASAN_OPTIONS="${ASAN_OPTIONS:-intercept_tls_get_addr=0}"  # as in scripts/sanitize.sh
log="$out/$name.log"
set +e
nice -n 10 "$out/fuzz_$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$out/artifacts/$name-" "$out/work/$name" \
  "tests/fuzz/corpus/$name" 2>&1 | tee "$log"
status=${PIPESTATUS[0]}
set -e
stat() { grep -o "^stat::$1: *[0-9]*" "$log" | tail -1 | grep -o '[0-9]*$' || echo 0; }
echo "fuzz-result: target=$name seconds=$seconds execs=$(stat number_of_executed_units)" \
  "exec_per_s=$(stat average_exec_per_sec) new_units=$(stat new_units_added)" \
  "peak_rss_mb=$(stat peak_rss_mb) exit=$status"
exit "$status"
