#!/bin/bash
# gallery/phases/: one run per phase at today's defaults, with its pictures and the order parameters
# that decided its label (docs/phases.md). The runs are points of the paper map, so they are the
# map's own; the gas point is the paper's box with 200 of its spheres (the full bed stays dense).
#
#   build/rheomap sweep gallery/sweeps/paper.toml --out gallery/sweeps/paper   # the map (hours on 2 cores)
#   gallery/phases/make.sh gallery/sweeps/paper [build/rheomap]
#
# Each point is analysed again with the binary given (its label by today's rules) and drawn with
# `rheomap render --snapshot --fields --size 640x360`; a point whose run.h5 the map folder no longer
# holds is run again as the sweep ran it (the same scene and overrides: the same run).
set -euo pipefail
map=${1:?usage: gallery/phases/make.sh MAP_DIR [RHEOMAP]}
bin=${2:-build/rheomap}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# name A_mm f_Hz what it shows
points=(
  "a0.5f15 0.5 15"
  "a2f15 2 15"
  "a3f30 3 30"
  "a4f60 4 60"
  "a4f30 4 30"
  "a5f60 5 60"
  "a5f120 5 120"
)

folder_of() {  # the map's folder of point (A mm, f Hz)
  python3 - "$map/sweep.json" "$1" "$2" <<'EOF'
import json, sys
sweep, a, f = json.load(open(sys.argv[1])), float(sys.argv[2]) / 1000, float(sys.argv[3])
keys = [x["key"] for x in sweep["axes"]]
for p in sweep["points"]:
    v = dict(zip(keys, p["values"]))
    if abs(v["drive.amplitude_m"] - a) < 1e-9 and abs(v["drive.frequency_hz"] - f) < 1e-9:
        print(p["folder"]); break
else:
    sys.exit(f"no point A = {sys.argv[2]} mm, f = {sys.argv[3]} Hz in {sys.argv[1]}")
EOF
}

rm -f "$here"/*.png
names=()
for entry in "${points[@]}"; do
  read -r name a f <<<"$entry"
  src="$map/$(folder_of "$a" "$f")"
  if [[ -f "$src/run.h5" ]]; then
    # A copy that reads the map's run.h5: the map's folder keeps its own summary and pictures.
    mkdir -p "$work/$name"
    cp "$src/summary.json" "$work/$name/"
    ln -s "$(cd "$src" && pwd)/run.h5" "$work/$name/run.h5"
  else
    # A map kept without its run files (gallery/sweeps/paper): the point again, as the sweep ran it.
    mapfile -t sets < <(python3 -c 'import json, sys; [print(x) for x in json.load(open(sys.argv[1]))["set"]]' "$map/sweep.json")
    args=()
    for kv in "${sets[@]}"; do args+=(--set "$kv"); done
    # The point's own values to the last digit (a linspace's 3 mm is 0.0030000000000000005).
    mapfile -t values < <(python3 - "$map/sweep.json" "$(basename "$src")" <<'EOF'
import json, sys
sweep = json.load(open(sys.argv[1]))
keys = [x["key"] for x in sweep["axes"]]
point = next(p for p in sweep["points"] if p["folder"] == sys.argv[2])
for k, v in zip(keys, point["values"]):
    print(f"{k}={v!r}")
EOF
    )
    for kv in "${values[@]}"; do args+=(--set "$kv"); done
    "$bin" run "$root/gallery/scenes/paper.toml" --out "$work/$name" --quiet --threads 1 --set output.analyze=true \
      "${args[@]}" --set run_control.replicas=1
  fi
  names+=("$name")
done
# The gas: 200 spheres of the paper's bed at A = 5 mm, f = 60 Hz.
"$bin" run "$root/gallery/scenes/paper.toml" --out "$work/n200a5f60" --quiet --set particles.count=200 \
  --set drive.amplitude_m=0.005 --set drive.frequency_hz=60 --set drive.cycles=80 --set drive.record_cycles=8 \
  --set output.frames_per_cycle=16
names+=(n200a5f60)

for name in "${names[@]}"; do
  "$bin" analyze "$work/$name" >/dev/null
  "$bin" render "$work/$name" --snapshot --fields --size 640x360 --quiet
  cp "$work/$name/snapshot.png" "$here/${name}_snapshot.png"
  cp "$work/$name/fields/packing_fraction.png" "$here/${name}_packing_fraction.png"
  cp "$work/$name/fields/packing_fraction_by_phase.png" "$here/${name}_by_phase.png"
done

python3 - "$work" "$map" "${names[@]}" >"$here/README.md" <<'EOF'
import collections, csv, json, os, sys
work, map_dir, names = sys.argv[1], sys.argv[2], sys.argv[3:]
print("# Phases of the paper scene, one run each\n")
print("Made by `gallery/phases/make.sh MAP_DIR` from the points of the paper map (gallery/sweeps/paper.toml:")
print("run control, at most 80 cycles, 8 recorded at 16 frames a cycle) and one run of 200 spheres for the")
print("gas; analysed and drawn with the landed code. The rules and what the numbers mean: docs/phases.md.")
table = os.path.join(map_dir, "sweep.csv")
if os.path.exists(table):
    count = collections.Counter(r["phase"] for r in csv.DictReader(open(table)) if r.get("phase"))
    print("The map's points by phase: " + ", ".join(f"{p} {n}" for p, n in sorted(count.items())) + "; where a phase")
    print("missing from it was looked for: docs/phases.md.\n")
else:
    print()
cols = [("flight_fraction", "flight"), ("phi_floor", "phi floor"), ("phi_max", "phi peak"), ("z_at_max_over_d", "z peak [d]"),
        ("period_cycles", "period"), ("collective_motion", "CM / fluct."), ("lid_impulse", "lid J / MAw"),
        ("lid_power_share", "lid work"), ("lid_temperature_ratio", "T lid / T peak"), ("convection", "rolls"),
        ("convection_noise", "noise"), ("convection_persistence", "halves corr."), ("undulation_over_d", "waves [d]"),
        ("column_wave", "column wave")]
print("`phi floor` is the densest the floor layer gets in any phase bin of the period, `phi peak` the")
print("time-averaged profile's peak: a bed that lands dense can read more in the first than in the second.")
print("`slab at lid`: a bed (not a gas) whose impulse on the lid per cycle is at least 0.1 M A omega.\n")
print("| run | A [mm] | f [Hz] | Gamma | S | phase | slab at lid | psi | " + " | ".join(h for _, h in cols) + " | pictures |")
print("|---" * (len(cols) + 9) + "|")
for n in names:
    j = json.load(open(f"{work}/{n}/summary.json"))
    o = j["order_parameters"]
    pics = ", ".join(f"[{t}]({n}_{s}.png)" for t, s in
                     [("snapshot", "snapshot"), ("packing fraction", "packing_fraction"), ("by phase", "by_phase")])
    cells = [n, f"{1000 * j['amplitude_m']:g}", f"{j['frequency_hz']:g}", f"{o['gamma']:.1f}", f"{o['shaking_strength']:.1f}",
             f"**{j['phase']}**", "yes" if j.get("lid_contact") else "no", j["psi"]["reported"]]
    cells += [f"{o[k]:.3g}" for k, _ in cols]
    print("| " + " | ".join(cells) + " | " + pics + " |")
longer = [n for n in names if json.load(open(f"{work}/{n}/summary.json"))["order_parameters"]["period_cycles"] > 1]
if longer:
    print(f"\nThe `by phase` pictures bin the motion's whole period, a row of eighths per cycle: {', '.join(longer)}")
    print("repeat only over several cycles (`period`), as the label read them (docs/phases.md).")
EOF
echo "gallery/phases: ${#names[@]} runs drawn"
