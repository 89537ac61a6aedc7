#!/usr/bin/env bash
# One big run on one thread against all cores: the paper scene scaled to 20 000 and 100 000
# spheres (gallery/scenes/paper_20k.toml, paper_100k.toml), the same settled bed (cached fill) and
# the same driven cycles; prints particle-steps per second and the parallel efficiency.
#   bash bench/threads.sh [20k|100k ...]      (CYCLES=2 by default)
# 100k settles its own bed first (random insertion, then 0.2 s of falling: over an hour on two
# cores); build/bench/big_bed 50 measures the same box from the 2000-sphere bed laid 50 times.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/rheomap ] || { echo "build first: bash scripts/setup.sh"; exit 2; }
cores=$(nproc)
cycles=${CYCLES:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for size in "${@:-20k 100k}"; do
  for size1 in $size; do
    scene=gallery/scenes/paper_$size1.toml
    declare -A rate
    for t in 1 "$cores"; do
      build/rheomap run "$scene" --out "$work/$size1-$t" --quiet --threads "$t" \
        --set drive.cycles="$cycles" --set drive.record_cycles=1
      rate[$t]=$(python3 -c "import json; print(json.load(open('$work/$size1-$t/summary.json'))['particle_steps_per_s'])")
    done
    python3 - "$size1" "$cores" "${rate[1]}" "${rate[$cores]}" <<'PY'
import sys
size, cores, r1, rn = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
print(f"{size}: 1 thread {r1:.3e}, {cores} threads {rn:.3e} particle-steps/s: speed-up {rn / r1:.2f}, efficiency {100 * rn / r1 / cores:.0f} %")
PY
  done
done
