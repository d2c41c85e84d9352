#!/usr/bin/env bash
# SPIR-V instruction counts per evaluation of the WGSL lights, against the
# naive cosine-space formula: gpu-tests/examples/shader_cost.rs (its doc
# comment describes the method), run from the `gpu-tests/` workspace
# member. Prints a Markdown table and the targets' verdicts.
#
# Needs spirv-opt and spirv-dis (SPIRV-Tools); installs Debian's or Ubuntu's
# `spirv-tools` package with apt-get when spirv-opt is missing.
#
#   scripts/shader-cost.sh                 # the table
#   scripts/shader-cost.sh --keep DIR      # also the SPIR-V and listings, in DIR
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
if ! command -v spirv-opt >/dev/null; then
    echo "spirv-opt not found: installing spirv-tools" >&2
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo=sudo
    $sudo apt-get update -qq
    $sudo apt-get install -y -qq spirv-tools
fi
cd "$root"
exec cargo run --quiet -p spotlight-gpu-tests --example shader_cost -- "$@"
