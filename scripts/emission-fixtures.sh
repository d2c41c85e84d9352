#!/usr/bin/env bash
# Regenerate the emission fixtures in tests/fixtures/emission/: total power
# and exact inverse-CDF quantiles of spot and cylinder lights, computed with
# mpmath at 50 significant digits by scripts/emission_fixtures.py (models,
# method and checks are described there and in
# tests/fixtures/emission/README.md).
#
# Needs python3 with the venv module; mpmath is installed from PyPI into a
# virtual environment under target/emission-venv (kept between runs).
#
#   bash scripts/emission-fixtures.sh            # from the repository root
#   JOBS=1 bash scripts/emission-fixtures.sh     # one worker process
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
command -v python3 >/dev/null || { echo "python3 not found" >&2; exit 1; }

venv="$root/target/emission-venv"
if [ ! -x "$venv/bin/python" ]; then
    mkdir -p "$root/target"
    python3 -m venv "$venv"
fi
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check 'mpmath==1.3.0'

out="$root/tests/fixtures/emission"
mkdir -p "$out"
jobs=${JOBS:-$(nproc 2>/dev/null || echo 1)}
exec "$venv/bin/python" "$root/scripts/emission_fixtures.py" --out "$out" --jobs "$jobs"
