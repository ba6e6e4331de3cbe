#!/usr/bin/env bash
# The test suite under sanitizers (docs/sanitizers.md), run by .ci/run after the
# normal tests:  scripts/sanitize.sh [asan|tsan|fuzz|all]   (default: all)
#   asan: every test, built with -fsanitize=address,undefined in build-asan/
#   tsan: the multi-threaded paths, built with -fsanitize=thread in build-tsan/
#   fuzz: the libFuzzer targets (clang-14) in build-fuzz/, each briefly over its corpus
# Any sanitizer report fails the run (-fno-sanitize-recover, halt_on_error).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
what=${1:-all}
jobs=$(nproc)
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

configure() {  # DIR ARGS...
  local dir=$1; shift
  [ -f "$dir/CMakeCache.txt" ] || cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@"
}

export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/tests/sanitizers/ubsan.supp"

run_asan() {
  configure build-asan -DLFVIEW_SANITIZE=address,undefined
  cmake --build build-asan -j "$jobs"
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1" \
  LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0" \
    ctest --test-dir build-asan --output-on-failure -j "$jobs" --timeout 600
}

# What ThreadSanitizer covers: the code that runs on threads of its own (the
# viewer's render worker and mailbox, prefetching, the kiosk's loader), the
# renderers and estimation wavefronts, and batch --jobs. Chosen to keep CI
# under 30 minutes on 2 cores (docs/sanitizers.md).
tsan_tests='render_worker|prefetch|vote session|kiosk|batch|fast vs reference|wavefront|disparity|viewer'

run_tsan() {
  configure build-tsan -DLFVIEW_SANITIZE=thread
  cmake --build build-tsan -j "$jobs" --target lfview lfview_tests
  LFVIEW_THREADS="${LFVIEW_TSAN_THREADS:-1}" \
  TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tests/sanitizers/tsan.supp" \
    ctest --test-dir build-tsan --output-on-failure -j "$jobs" --timeout 600 -R "$tsan_tests" -E '^screenshot'
}

run_fuzz() {
  CC=clang-14 CXX=clang++-14 configure build-fuzz -DLFVIEW_FUZZ=ON -DBUILD_TESTING=OFF
  cmake --build build-fuzz -j "$jobs"
  ctest --test-dir build-fuzz --output-on-failure -j "$jobs" -L fuzz
}

case $what in
  asan) run_asan ;;
  tsan) run_tsan ;;
  fuzz) run_fuzz ;;
  all) run_asan; run_tsan; run_fuzz ;;
  *) echo "usage: scripts/sanitize.sh [asan|tsan|fuzz|all]" >&2; exit 2 ;;
esac
