#!/usr/bin/env bash
# CI: every C++ source file is formatted by the repository's .clang-format
# (Debian's clang-format 14). Prints each file that is not, with the first
# lines of its diff; exits 1 if any. Fix with: scripts/check-format.sh --fix
set -euo pipefail
cd "$(dirname "$0")/.."
CLANG_FORMAT=${CLANG_FORMAT:-clang-format-14}
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc')
if [ "${1:-}" = "--fix" ]; then
  "$CLANG_FORMAT" -i "${files[@]}"
  exit 0
fi
bad=0
for f in "${files[@]}"; do
  if ! diff -q <("$CLANG_FORMAT" "$f") "$f" >/dev/null; then
    echo "not formatted: $f"
    diff -u "$f" <("$CLANG_FORMAT" "$f") | sed -n '3,12p'
    bad=1
  fi
done
if [ "$bad" = 1 ]; then
  echo "check-format: run scripts/check-format.sh --fix (clang-format 14, .clang-format)"
  exit 1
fi
echo "check-format: ${#files[@]} files clean"
