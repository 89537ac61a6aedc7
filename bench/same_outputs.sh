#!/usr/bin/env bash
# Do two builds write the same files? For changes meant to change no behaviour (a refactor).
#   bash bench/same_outputs.sh OLD_BINARY NEW_BINARY [WORK_DIR]
# Each binary runs the demo's run of the paper scene and the quick 3 x 3 sweep (SWEEP=0: the run
# only; CYCLES=N: the run's length, default the demo's 6), each with its own empty fill cache, so
# the settling is compared too. Then: h5diff on every run.h5 and fields.h5, summary.json compared
# as JSON without the wall times and cache paths, sweep.csv without wall_s, sweep.json and the
# pictures byte for byte. Exit 0 when everything is the same, 1 otherwise.
set -uo pipefail
cd "$(dirname "$0")/.."
old=$(realpath "$1") new=$(realpath "$2") work=${3:-$(mktemp -d)}
cycles=${CYCLES:-6}
record=$((cycles < 4 ? cycles : 4))
failed=0
for side in old new; do
  bin=${!side}
  rm -rf "$work/$side" && mkdir -p "$work/$side/cache"
  "$bin" run gallery/scenes/paper.toml --out "$work/$side/demo" --cache-dir "$work/$side/cache" --quiet \
    --set drive.cycles="$cycles" --set drive.record_cycles="$record" --set output.frames_per_cycle=16 ||
    { echo "$side: the run failed"; failed=1; }
  if [ "${SWEEP:-1}" != 0 ]; then
    "$bin" sweep gallery/sweeps/quick.toml --out "$work/$side/quick" --cache-dir "$work/$side/cache" --quiet ||
      { echo "$side: the sweep failed"; failed=1; }
  fi
done
differ=$failed compared=0
same_json() {  # summary.json without what a run may not repeat: its wall times and cache paths
  python3 - "$1" "$2" <<'PY'
import json, sys
skip = {'wall_s', 'drive_wall_s', 'particle_steps_per_s', 'cache_file', 'from_cache'}
def strip(x):
    if isinstance(x, dict): return {k: strip(v) for k, v in x.items() if k not in skip}
    if isinstance(x, list): return [strip(v) for v in x]
    return x
sys.exit(0 if strip(json.load(open(sys.argv[1]))) == strip(json.load(open(sys.argv[2]))) else 1)
PY
}
for dir in $(cd "$work/old" && find . -name run.h5 -printf '%h\n' | sort); do
  for f in run.h5 fields.h5; do
    [ -e "$work/old/$dir/$f" ] || continue
    compared=$((compared + 1))
    if h5diff -q "$work/old/$dir/$f" "$work/new/$dir/$f" > /dev/null 2>&1; then echo "same: $dir/$f"; else echo "DIFFERS: $dir/$f"; differ=1; fi
  done
  if same_json "$work/old/$dir/summary.json" "$work/new/$dir/summary.json"; then echo "same: $dir/summary.json"
  else echo "DIFFERS: $dir/summary.json"; differ=1; fi
done
if [ -d "$work/old/quick" ]; then
  without_wall() { awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "wall_s") w = i } { s = ""; for (i = 1; i <= NF; ++i) if (i != w) s = s $i ","; print s }' "$1"; }
  if [ "$(without_wall "$work/old/quick/sweep.csv")" == "$(without_wall "$work/new/quick/sweep.csv")" ]; then echo "same: quick/sweep.csv (but wall_s)"
  else echo "DIFFERS: quick/sweep.csv"; differ=1; fi
  for f in sweep.json phase_map.png damping_contour.png montage.png; do
    if cmp -s "$work/old/quick/$f" "$work/new/quick/$f"; then echo "same: quick/$f"; else echo "DIFFERS: quick/$f"; differ=1; fi
  done
fi
if ((compared == 0)); then echo "nothing to compare"; differ=1; fi
echo "$work"
exit $differ
