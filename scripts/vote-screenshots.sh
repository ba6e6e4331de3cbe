#!/usr/bin/env bash
# Retakes the voting screenshots in screenshots/ (vote-*.png) from the example
# session, headless at 1280x720. Look at them before committing.
set -euo pipefail
cd "$(dirname "$0")/.."
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p screenshots
cat > "$tmp/script.txt" <<SCRIPT
shot screenshots/vote-start.png
key Enter
wait 1500
vote 2
wait 500
key Enter
wait 2000
key 5
shot screenshots/vote-pair.png
key Enter
shot screenshots/vote-interstitial.png
wait 500
wait 1000
fail-writes always
vote -1
shot screenshots/vote-save-failed.png
fail-writes 0
wait 1000
key Ctrl+Shift+Q
SCRIPT
examples/vote-demo/run.sh --participant P001 --votes "$tmp/votes.csv" --size 1280x720 --script "$tmp/script.txt"
