#!/usr/bin/env bash
# Re-render the POV-Ray conformance fixtures in tests/fixtures/povray/.
#
# Needs POV-Ray 3.7 (`povray` on PATH, or POVRAY=/path/to/povray) and
# python3 (standard library only). Each case is one small orthographic render
# of a single light over a white plane; scripts/povray_fixtures.py holds the
# case list, the scene template and the pixel-to-point mapping, and the
# format is described in tests/fixtures/povray/README.md.
#
#   scripts/povray-fixtures.sh            # all cases
#   scripts/povray-fixtures.sh narrow     # only cases whose name contains "narrow"
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
povray=${POVRAY:-povray}
command -v "$povray" >/dev/null || { echo "povray not found (set POVRAY=...)" >&2; exit 1; }
command -v python3 >/dev/null || { echo "python3 not found" >&2; exit 1; }
"$povray" --version 2>&1 | grep -q 'POV-Ray 3\.7' ||
    echo "warning: fixtures are meant to come from POV-Ray 3.7" >&2

out="$root/tests/fixtures/povray"
args=(--povray "$povray" --out "$out")
if [ $# -gt 0 ]; then
    args+=(--only "$1")
else
    # A full run starts clean so renamed or removed cases leave no stale files.
    mkdir -p "$out"
    find "$out" -maxdepth 1 -name '*.txt' -delete
fi
exec python3 "$root/scripts/povray_fixtures.py" "${args[@]}"
