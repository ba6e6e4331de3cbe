#!/usr/bin/env bash
# Builds (if needed) and runs the whole test suite through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
# No retries: a test that fails under load is fixed (it waits for events,
# never for times), not run again.
ctest --test-dir build --output-on-failure -j "$(nproc)"
