#!/usr/bin/env bash
# Re-render the POV-Ray conformance fixtures: the single-light family in
# tests/fixtures/povray/ and the area-light family (area lights, parallel
# lights, soft shadows) in tests/fixtures/povray/area/.
#
# Needs POV-Ray 3.7 (`povray` on PATH, or POVRAY=/path/to/povray) and
# python3 (standard library only). Each case is one small orthographic render
# of a single light over a white plane; scripts/povray_fixtures.py holds the
# single-light case list, the scene template and the pixel-to-point mapping,
# scripts/povray_area_fixtures.py the area family. The formats are described
# in tests/fixtures/povray/README.md and tests/fixtures/povray/area/README.md.
#
#   scripts/povray-fixtures.sh            # both families, all cases
#   scripts/povray-fixtures.sh area       # the whole area family only
#   scripts/povray-fixtures.sh narrow     # only cases (of either family) whose
#                                         # name contains "narrow"
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
povray=${POVRAY:-povray}
# POV-Ray 3.7 is Debian's `povray` package (3.7.0.10 here): installed on
# first use where apt-get is available, as the other oracles' scripts
# install theirs from PyPI.
if ! command -v "$povray" >/dev/null && [ "$povray" = povray ] && command -v apt-get >/dev/null; then
    sudo=$([ "$(id -u)" = 0 ] || echo sudo)
    $sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq povray
fi
command -v "$povray" >/dev/null || { echo "povray not found (set POVRAY=...)" >&2; exit 1; }
command -v python3 >/dev/null || { echo "python3 not found" >&2; exit 1; }
"$povray" --version 2>&1 | grep -q 'POV-Ray 3\.7' ||
    echo "warning: fixtures are meant to come from POV-Ray 3.7" >&2

out="$root/tests/fixtures/povray"
area_out="$out/area"
args=(--povray "$povray")
clean=()
if [ $# -eq 0 ]; then
    args+=(--out "$out" --area-out "$area_out")
    clean=("$out" "$area_out")
elif [ "$1" = area ]; then
    args+=(--area-out "$area_out")
    clean=("$area_out")
else
    args+=(--out "$out" --area-out "$area_out" --only "$1")
fi
# A whole-family run starts clean so renamed or removed cases leave no stale
# files (README.md is not a .txt; -maxdepth 1 keeps area/ out of the first).
for dir in ${clean[@]+"${clean[@]}"}; do
    mkdir -p "$dir"
    find "$dir" -maxdepth 1 -name '*.txt' -delete
done
exec python3 "$root/scripts/povray_fixtures.py" "${args[@]}"
