#!/usr/bin/env bash
# Same-run speed comparison of a base commit against the working tree.
#
#   scripts/bench-compare.sh BASE [FILTER]
#
# Checks BASE out in a git worktree, links both builds of `spotlight` into
# one binary (bench-compare/main.rs; the base's package version is renamed
# so that cargo takes both) and runs every benchmark whose name contains
# FILTER on both, round after round, alternating which goes first. Prints
# a markdown table of head/base time ratios (median over the rounds, with
# the lowest and highest round): below 1 means the working tree is faster.
# Only these ratios mean anything on a shared machine.
#
# Benchmarks of the compat profiles run only when BASE has
# `spotlight::compat`. Build products go to target/bench-compare/.
set -euo pipefail
if [ $# -lt 1 ]; then
    sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
fi
base_rev=$(git rev-parse --verify "$1^{commit}")
filter=${2:-}
top=$(git rev-parse --show-toplevel)
work="$top/target/bench-compare"
tree="$work/base"
mkdir -p "$work"

# The base in a worktree, kept between runs at the same commit (cargo
# then rebuilds only the working tree's side).
if [ "$(git -C "$tree" rev-parse HEAD 2>/dev/null)" != "$base_rev" ]; then
    if [ -e "$tree" ]; then
        git -C "$top" worktree remove --force "$tree" 2>/dev/null || rm -rf "$tree"
    fi
    git -C "$top" worktree prune
    git -C "$top" worktree add --detach --quiet "$tree" "$base_rev"
    # A version no other spotlight has, so that both can be dependencies;
    # and no workspace of its own (its members are not needed here).
    sed -i '0,/^version = .*/s//version = "0.0.0-base"/' "$tree/Cargo.toml"
    sed -i '/^\[workspace\]/,/^\[/{/^\[workspace\]/d;/^members/d;/^resolver/d;/^exclude/d}' "$tree/Cargo.toml"
fi

features=()
[ -d "$tree/src/compat" ] && [ -d "$top/src/compat" ] && features+=(compat)

crate="$work/crate"
mkdir -p "$crate"
cat >"$crate/Cargo.toml" <<TOML
[package]
name = "bench-compare"
version = "0.0.0"
edition = "2021"
publish = false

[workspace]

[[bin]]
name = "bench-compare"
path = "$top/bench-compare/main.rs"

[dependencies]
base = { package = "spotlight", path = "$tree" }
head = { package = "spotlight", path = "$top" }

[features]
compat = []

[profile.release]
debug = 1
TOML
# The same lock file as the working tree, so that both builds resolve
# glam and libm alike.
cp "$top/Cargo.lock" "$crate/Cargo.lock" 2>/dev/null || true

echo "base: $(git -C "$top" log -1 --format='%h %s' "$base_rev" | cut -c1-100)"
echo "head: working tree of $(git -C "$top" log -1 --format='%h' HEAD)$(git -C "$top" diff --quiet HEAD -- src || echo ' (with uncommitted changes in src/)')"
echo "cpu:  $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores, kernels: $(grep -o -m1 -w 'avx512f' /proc/cpuinfo || grep -o -m1 -w 'avx2' /proc/cpuinfo || echo sse2)"
echo "rustc: $(rustc --version)"
echo
CARGO_TARGET_DIR="$work/target" cargo build --release --quiet \
    --manifest-path "$crate/Cargo.toml" ${features:+--features "${features[*]}"}
"$work/target/release/bench-compare" "$filter"
