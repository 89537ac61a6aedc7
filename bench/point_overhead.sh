#!/usr/bin/env bash
# What a sweep point costs besides its simulation: its analysis (coarse-grained fields, damping,
# phase: `rheomap analyze`, as the sweep runs it in each point) and its share of the sweep's
# pictures (`rheomap map`: phase map, damping contour, montage), against the simulation's
# wall time, at the map's cheapest points (bench/point_overhead.toml). Issue 7 asks for <= 10 %.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/rheomap ] || { echo "build first: bash scripts/setup.sh"; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp build/rheomap "$work/rheomap"
"$work/rheomap" sweep bench/point_overhead.toml --out "$work/s" --jobs 1 --quiet
seconds() { local t0 t1; t0=$(date +%s.%N); "$@" > /dev/null; t1=$(date +%s.%N); python3 -c "print($t1 - $t0)"; }
maps=$(seconds "$work/rheomap" map "$work/s" --quiet)
points=$(ls -d "$work"/s/p[0-9]* | wc -l)
for d in "$work"/s/p[0-9]*; do
  a=$(seconds "$work/rheomap" analyze "$d" --quiet)
  python3 - "$d" "$a" "$maps" "$points" <<'PY'
import json, sys, os
d, analysis, maps, points = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
s = json.load(open(os.path.join(d, "summary.json")))
sim = s["wall_s"]
share = maps / points
print(f"A = {1e3 * s['amplitude_m']:.1f} mm, f = {s['frequency_hz']:.0f} Hz: simulation {sim:.1f} s, "
      f"analysis {analysis:.2f} s, pictures {share:.2f} s (of {maps:.2f} s for {points} points): "
      f"{100 * (analysis + share) / sim:.1f} % of the simulation")
PY
done
