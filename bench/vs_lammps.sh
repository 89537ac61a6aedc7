#!/usr/bin/env bash
# rheomap against LAMMPS (Debian package `lammps`) on the paper scene in vibration: same settled
# particles, box, drive (A = 2 mm, f = 30 Hz), contact model and time step; one core each.
# Prints both rates in particle-steps per second and their ratio. How the models are matched:
# bench/RESULTS.md.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v lmp > /dev/null || { echo "needs LAMMPS: apt-get install lammps"; exit 2; }
[ -x build/rheomap ] || { echo "build first: bash scripts/setup.sh"; exit 2; }
cycles=${CYCLES:-2}        # measured cycles, after two warm-up cycles
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT

read -r dt scale < <(build/bench/export_lammps_data gallery/scenes/paper.toml "$work/bed.data")
# The moduli at rheomap's stiffness scale: steel E; the walls' steel-Perspex E* / 1.3 and k_t = 8 G*.
E_steel=$(python3 -c "print(f'{2.0e11 * $scale:.6g}')")
E_wall=$(python3 -c "print(f'{2.85e9 * $scale:.6g}')")
kt_wall=$(python3 -c "print(f'{4.9e9 * $scale:.6g}')")
steps_per_cycle=$(python3 -c "print(round(1/30/$dt))")
warm=$((2 * steps_per_cycle))
measured=$((cycles * steps_per_cycle))

# LAMMPS 2022's `damping tsuji` gives 0.943 for 0.92; 0.8888 gives 0.920. Walls: hertz/material
# walls are 1.3x too stiff, so E/1.3, and the wall's tangential stiffness is passed explicitly,
# k_t = 8 G* with the steel-Perspex G*.
cat > "$work/in.paper" <<LMP
units si
atom_style sphere
boundary f f f
newton off
comm_modify vel yes
read_data $work/bed.data
pair_style granular
pair_coeff * * hertz/material $E_steel 0.8888 0.3 tangential mindlin NULL 1.0 0.3 damping tsuji rolling sds 0.0 0.0 0.01
variable zb equal 0.002*sin(2*PI*30.0*time)
region box block 0 0.100 0 0.006 0 0.050 side in units box move NULL NULL v_zb
fix walls all wall/gran/region granular hertz/material $E_wall 0.8888 0.3 tangential mindlin $kt_wall 1.0 0.3 damping tsuji rolling sds 0.0 0.0 0.01 region box
fix g all gravity 9.81 vector 0 0 -1
fix move all nve/sphere
neighbor 0.0002 bin
neigh_modify delay 0 every 1 check yes
timestep $dt
thermo 10000
run $warm
run $measured
LMP
lmp -in "$work/in.paper" -log "$work/log.lammps" -screen none
lammps_rate=$(python3 - "$work/log.lammps" <<'PY'
import re, sys
loops = re.findall(r"Loop time of ([0-9.eE+-]+) on 1 procs for ([0-9]+) steps with ([0-9]+) atoms", open(sys.argv[1]).read())
t, steps, atoms = loops[-1]
print(int(steps) * int(atoms) / float(t))
PY
)

build/rheomap run gallery/scenes/paper.toml --out "$work/rheomap" --quiet --threads 1 \
  --set drive.cycles=$((cycles + 2)) --set drive.record_cycles=1
rheomap_rate=$(python3 -c "import json; print(json.load(open('$work/rheomap/summary.json'))['particle_steps_per_s'])")

python3 - "$lammps_rate" "$rheomap_rate" "$dt" "$scale" <<'PY'
import sys
l, r, dt, scale = map(float, sys.argv[1:])
print(f"paper scene, 2000 spheres, A = 2 mm, f = 30 Hz, dt = {dt:.4g} s, stiffness scale {scale:.4g}, one core each")
print(f"LAMMPS  : {l:.3e} particle-steps/s")
print(f"rheomap : {r:.3e} particle-steps/s")
print(f"ratio   : {r / l:.2f} x LAMMPS")
PY
