#!/usr/bin/env bash
# The refined map against the full grid at the same resolution, in one invocation: both sweeps run
# (JOBS at a time), timed, then compared point by point (bench/compare_maps.py: points run,
# core-seconds, the label of every grid point, psi where the refined map inferred it).
#   bash bench/refined_map.sh [FULL.toml REFINED.toml OUT_DIR]
# Defaults: gallery/sweeps/paper.toml, gallery/sweeps/paper_refined.toml, runs/refined_bench.
# FULL_DIR=DIR: the full grid has run there already; the refined map is then replayed from it
# (rheomap sweep --reuse: its points linked in, nothing run), which gives its points and labels
# exactly, and its cost as the core-seconds of the points it takes.
set -euo pipefail
cd "$(dirname "$0")/.."
full_toml=${1:-gallery/sweeps/paper.toml}
refined_toml=${2:-gallery/sweeps/paper_refined.toml}
out=${3:-runs/refined_bench}
jobs=${JOBS:-2}
[ -x build/rheomap ] || { echo "build first: bash scripts/setup.sh"; exit 2; }
mkdir -p "$out"
tolerance=$(sed -n 's/^psi_tolerance *= *//p' "$refined_toml" | head -1)
if [ -n "${FULL_DIR:-}" ]; then
  full=$FULL_DIR
  t0=$(date +%s.%N)
  build/rheomap sweep "$refined_toml" --out "$out/refined" --jobs "$jobs" --reuse "$full" --quiet
  t1=$(date +%s.%N)
  echo "refined map replayed from $full in $(python3 -c "print(f'{$t1 - $t0:.1f}')") s of wall time"
else
  full=$out/full
  t0=$(date +%s.%N)
  build/rheomap sweep "$full_toml" --out "$full" --jobs "$jobs" --quiet
  t1=$(date +%s.%N)
  build/rheomap sweep "$refined_toml" --out "$out/refined" --jobs "$jobs" --quiet
  t2=$(date +%s.%N)
  python3 -c "print(f'wall time, {$jobs} jobs: full grid {$t1 - $t0:.0f} s, refined map {$t2 - $t1:.0f} s ({100 * ($t2 - $t1) / ($t1 - $t0):.0f} %)')"
fi
python3 bench/compare_maps.py "$full" "$out/refined" "${tolerance:-0.1}"
