#!/usr/bin/env bash
# The test suite under sanitizers (docs/sanitizers.md), run by .ci/run after the
# normal tests:  scripts/sanitize.sh [asan|tsan|all]   (default: all)
#   asan: build-asan/ (clang-14, -fsanitize=address,undefined, -O1): every test,
#         then each fuzz target briefly over its corpus (ctest label fuzz)
#   tsan: build-tsan/ (clang-14, -fsanitize=thread, -O1): the multi-threaded paths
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

configure() {  # DIR ARGS...: -O1 keeps the instrumented builds quick to compile and run
  local dir=$1; shift
  [ -f "$dir/CMakeCache.txt" ] || CC=clang-14 CXX=clang++-14 cmake -S . -B "$dir" -G Ninja \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -DNDEBUG" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -DNDEBUG" "${launcher[@]}" "$@"
}

export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/tests/sanitizers/ubsan.supp"

run_asan() {
  configure build-asan -DLFVIEW_SANITIZE=address,undefined -DLFVIEW_FUZZ=ON
  cmake --build build-asan -j "$jobs"
  # intercept_tls_get_addr=0: clang-14's LeakSanitizer misreads some dynamic TLS
  # blocks (Mesa's) as glibc-2.19 headers and its tracer then dies on exit
  # ("Tracer caught signal 11"), failing a test that passed (docs/sanitizers.md).
  local asan="strict_string_checks=1:detect_stack_use_after_return=1:intercept_tls_get_addr=0"
  export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
  ASAN_OPTIONS="detect_leaks=1:$asan" \
    ctest --test-dir build-asan --output-on-failure -j "$jobs" --timeout 900 -E '^viewer\.window_smoke$'
  # The GL driver under Xvfb leaks from a module it has unloaded by exit, which
  # no suppression can name (docs/sanitizers.md): memory errors only there.
  ASAN_OPTIONS="detect_leaks=0:$asan" \
    ctest --test-dir build-asan --output-on-failure --timeout 900 -R '^viewer\.window_smoke$'
}
# What ThreadSanitizer covers: the code that runs on threads of its own (the
# viewer's render worker and mailbox, prefetching, the kiosk's loader), the
# renderers and estimation wavefronts, and batch --jobs. Chosen to keep CI
# under 30 minutes on 2 cores (docs/sanitizers.md).
tsan_tests='RenderWorker|prefetch|vote session|kiosk|batch|fast path|disparity|shot'

run_tsan() {
  configure build-tsan -DLFVIEW_SANITIZE=thread
  cmake --build build-tsan -j "$jobs" --target lfview lfview_tests
  LFVIEW_THREADS="${LFVIEW_TSAN_THREADS:-1}" \
  TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tests/sanitizers/tsan.supp" \
    ctest --test-dir build-tsan --output-on-failure -j "$jobs" --timeout 900 -R "$tsan_tests" -E '^screenshot'
}

case $what in
  asan) run_asan ;;
  tsan) run_tsan ;;
  all) run_asan; run_tsan ;;
  *) echo "usage: scripts/sanitize.sh [asan|tsan|all]" >&2; exit 2 ;;
esac
