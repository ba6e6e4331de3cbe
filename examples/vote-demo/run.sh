#!/usr/bin/env bash
# The example voting session on the embedded demo light field: renders the
# stimuli with `lfview render demo` (once), then runs `lfview vote` full screen.
# Extra arguments go to `lfview vote` (e.g. --windowed, --participant ann).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../.."
lfview="$root/build/lfview"
[ -x "$lfview" ] || "$root/scripts/build.sh"
mkdir -p "$here/stimuli"
render() {  # NAME ARGS...: render once, keep it afterwards
  local out="$here/stimuli/$1.png"; shift
  [ -f "$out" ] || "$lfview" render demo "$@" -o "$out" >/dev/null
}
render demo-av --algo av
render demo-ssp-7 --algo ssp --ps 7
render demo-ssp-11 --algo ssp --ps 11
render demo-sspb-7 --algo sspb --ps 7 --ws 9
render demo-sspb-11 --algo sspb --ps 11 --ws 15
render demo-sspb-15 --algo sspb --ps 15 --ws 21
render demo-sspb-11-23 --algo sspb --ps 11 --ws 23
render demo-db --algo db --alpha 0.0625 --wsp 2
exec "$lfview" vote "$here/session.json" "$@"
