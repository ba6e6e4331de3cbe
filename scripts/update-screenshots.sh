#!/usr/bin/env bash
# Re-takes the screenshot references in screenshots/ (all, or the NAMEs
# given) from screenshots/cases.txt. A deliberate step: look at every changed
# picture (git diff --stat screenshots/, an image viewer) before committing.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >/dev/null
grep -E '^[a-z0-9-]+:' screenshots/cases.txt | while IFS= read -r line; do
  name=${line%%:*}
  args=${line#*:}
  args=${args//@SHARED@/${LFVIEW_SHARED_DIR:-$PWD/../shared}}
  if [ $# -gt 0 ] && [[ ! " $* " =~ " $name " ]]; then continue; fi
  # The options are shell words (quotes group a --do script), as CMake's separate_arguments reads them.
  # llvmpipe, as the tests use (tests/screenshots.cmake).
  eval "LIBGL_ALWAYS_SOFTWARE=1 ./build/lfview shot $args -o build/screenshots/$name.png --reference screenshots/$name.png --update"
done
