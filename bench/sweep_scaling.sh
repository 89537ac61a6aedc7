#!/usr/bin/env bash
# A sweep on all cores against one (bench/sweep_scaling.toml: 9 points, settled bed cached):
# wall time of each and the efficiency. Each point is its own process on one thread.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/rheomap ] || { echo "build first: bash scripts/setup.sh"; exit 2; }
cores=$(nproc)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp build/rheomap "$work/rheomap"  # the points run this copy, so a rebuild meanwhile cannot touch them
declare -A wall
for jobs in "$cores" 1; do
  start=$(date +%s.%N)
  "$work/rheomap" sweep bench/sweep_scaling.toml --out "$work/j$jobs" --jobs "$jobs" --quiet
  wall[$jobs]=$(python3 -c "print($(date +%s.%N) - $start)")
done
python3 - "$cores" "${wall[1]}" "${wall[$cores]}" <<'PY'
import sys
cores, w1, wn = int(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3])
print(f"sweep of 9 points: 1 job {w1:.1f} s, {cores} jobs {wn:.1f} s: speed-up {w1 / wn:.2f}, efficiency {100 * w1 / wn / cores:.0f} %")
PY
