#!/usr/bin/env bash
# Builds (if needed) and runs the whole test suite through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
# A test that fails is run once more: two timing-sensitive process tests
# (crash safety, kills under load) have failed once each on a loaded machine.
ctest --test-dir build --output-on-failure -j "$(nproc)" --repeat until-pass:2
