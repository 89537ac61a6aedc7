#!/usr/bin/env bash
# Two rheomap binaries against each other, interleaved (the machine's speed drifts): the paper
# scene, 4 cycles from the settled bed, REPEAT times, and the solid point (A = 0.5 mm, f = 15 Hz,
# every sphere in contact), 1 cycle, REPEAT_SOLID times. Prints particle-steps/s of each run.
# bash bench/ab_builds.sh OLD_BINARY NEW_BINARY
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -eq 2 ] || { echo "usage: $0 OLD_BINARY NEW_BINARY" >&2; exit 2; }
old=$1 new=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rate() { python3 -c "import json; print(json.load(open('$1/summary.json'))['particle_steps_per_s'])"; }
one() {  # label binary tag args...
  local label=$1 bin=$2 tag=$3; shift 3
  rm -rf "$work/$tag"
  "$bin" run gallery/scenes/paper.toml --out "$work/$tag" --threads 1 --quiet "$@"
  echo "$label $tag $(rate "$work/$tag")"
}
for r in $(seq "${REPEAT:-3}"); do
  for tag in old new; do
    bin=$old; [ $tag = new ] && bin=$new
    one paper "$bin" $tag --set drive.cycles=4 --set drive.record_cycles=1
  done
done
for r in $(seq "${REPEAT_SOLID:-2}"); do
  for tag in old new; do
    bin=$old; [ $tag = new ] && bin=$new
    one solid "$bin" $tag --set drive.amplitude_m=0.0005 --set drive.frequency_hz=15 --set drive.cycles=1 --set drive.record_cycles=1
  done
done
