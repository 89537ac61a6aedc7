#!/usr/bin/env bash
# rheomap against LAMMPS (Debian package `lammps`) on the paper scene in vibration: same settled
# particles, box, drive (A = 2 mm, f = 30 Hz), contact model and time step; one core each.
# Prints both rates in particle-steps per second (best of REPEAT=3 interleaved runs), their ratio,
# and both codes' callgrind instructions per particle-step. How the models are matched:
# docs/performance.md.
# REGIME=automatic (default): rheomap's own settings (automatic stiffness and step, Perspex walls).
# REGIME=peers: the settings LAMMPS and LIGGGHTS users run this scene with: stiffness scale 1e-3,
# steel walls, dt = 6.8e-6 s (0.2 of the Rayleigh time).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v lmp > /dev/null || { echo "needs LAMMPS: apt-get install lammps"; exit 2; }
[ -x build/rheomap ] || { echo "build first: bash scripts/setup.sh"; exit 2; }
cycles=${CYCLES:-2}        # measured cycles, after two warm-up cycles
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT

regime=${REGIME:-automatic}
case "$regime" in
  automatic) keys=() ;;
  peers) keys=(numerics.stiffness_scale=0.001 numerics.dt_s=6.8e-6 'container.wall_material="steel"') ;;
  *) echo "REGIME is automatic or peers"; exit 2 ;;
esac
sets=()
for k in "${keys[@]}"; do sets+=(--set "$k"); done
read -r dt scale < <(build/bench/export_lammps_data gallery/scenes/paper.toml "$work/bed.data" "${sets[@]}")
# The moduli at rheomap's stiffness scale: steel E; the walls' E / 1.3 (LAMMPS's hertz/material wall
# is 1.3 x too stiff) and k_t = 8 G* passed explicitly: steel-Perspex E* / 1.3 and its 8 G*, or
# steel's E / 1.3 and 8 G* = 2 E / ((2 - nu)(1 + nu)).
E_steel=$(python3 -c "print(f'{2.0e11 * $scale:.6g}')")
if [ "$regime" = peers ]; then
  E_wall=$(python3 -c "print(f'{2.0e11 / 1.3 * $scale:.6g}')")
  kt_wall=$(python3 -c "print(f'{2 * 2.0e11 / (1.7 * 1.3) * $scale:.6g}')")
else
  E_wall=$(python3 -c "print(f'{2.85e9 * $scale:.6g}')")
  kt_wall=$(python3 -c "print(f'{4.9e9 * $scale:.6g}')")
fi
steps_per_cycle=$(python3 -c "print(round(1/30/$dt))")
warm=$((2 * steps_per_cycle))
measured=$((cycles * steps_per_cycle))

# LAMMPS 2022's `damping tsuji` gives 0.943 for 0.92; 0.8888 gives 0.920. Walls: hertz/material
# walls are 1.3x too stiff, so E/1.3, and the wall's tangential stiffness is passed explicitly,
# k_t = 8 G* with the steel-Perspex G*.
# One input, two uses: the timed run ($warm steps, then $measured) and the counted one (0, then 2000).
lammps_input() {
cat <<LMP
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
run $1
run $2
LMP
}
lammps_input "$warm" "$measured" > "$work/in.paper"

# The machine is noisy (the same run varies by a third): REPEAT interleaved runs of each code,
# the best rate of each compared.
repeat=${REPEAT:-3}
lammps_rates=() rheomap_rates=()
for ((k = 0; k < repeat; ++k)); do
  lmp -in "$work/in.paper" -log "$work/log.lammps" -screen none
  lammps_rates+=("$(python3 - "$work/log.lammps" <<'PY'
import re, sys
loops = re.findall(r"Loop time of ([0-9.eE+-]+) on 1 procs for ([0-9]+) steps with ([0-9]+) atoms", open(sys.argv[1]).read())
t, steps, atoms = loops[-1]
print(int(steps) * int(atoms) / float(t))
PY
)")
  build/rheomap run gallery/scenes/paper.toml --out "$work/rheomap" --quiet --threads 1 "${sets[@]}" \
    --set drive.cycles=$((cycles + 2)) --set drive.record_cycles=1 --set 'run_control.mode="fixed"' 
  rheomap_rates+=("$(python3 -c "import json; print(json.load(open('$work/rheomap/summary.json'))['particle_steps_per_s'])")")
done

# Instructions (callgrind: the same count on a busy machine) for the first 2000 steps of the drive
# from the settled bed, in both codes: LAMMPS counted inside Verlet::run, rheomap between its
# markers (bench/core_instructions.cpp).
counted=2000
lammps_input 0 "$counted" > "$work/in.count"
valgrind --tool=callgrind --callgrind-out-file="$work/cg.lammps" --toggle-collect='LAMMPS_NS::Verlet::run(int)' \
  lmp -in "$work/in.count" -log "$work/log.count" -screen none 2> "$work/cg.lammps.log"
valgrind --tool=callgrind --callgrind-out-file="$work/cg.rheomap" --instr-atstart=no \
  build/bench/core_instructions "$counted" 0 "${keys[@]}" > /dev/null 2> "$work/cg.rheomap.log"
lammps_instr=$(grep -o "Collected : [0-9]*" "$work/cg.lammps.log" | grep -o "[0-9]*$")
rheomap_instr=$(grep -o "Collected : [0-9]*" "$work/cg.rheomap.log" | grep -o "[0-9]*$")

python3 - "$dt" "$scale" "${lammps_rates[*]}" "${rheomap_rates[*]}" "$lammps_instr" "$rheomap_instr" "$counted" "$regime" <<'PY'
import sys
dt, scale = float(sys.argv[1]), float(sys.argv[2])
l = [float(x) for x in sys.argv[3].split()]
r = [float(x) for x in sys.argv[4].split()]
li, ri, steps = int(sys.argv[5]), int(sys.argv[6]), int(sys.argv[7])
fmt = lambda v: " ".join(f"{x:.3e}" for x in v)
print(f"paper scene ({sys.argv[8]} regime), 2000 spheres, A = 2 mm, f = 30 Hz, dt = {dt:.4g} s, stiffness scale {scale:.4g}, one core each")
print(f"LAMMPS  : {max(l):.3e} particle-steps/s (best of {fmt(l)})")
print(f"rheomap : {max(r):.3e} particle-steps/s (best of {fmt(r)})")
print(f"ratio   : {max(r) / max(l):.2f} x LAMMPS (best against best; run by run: {' '.join(f'{b / a:.2f}' for a, b in zip(l, r))})")
pl, pr = li / (steps * 2000), ri / (steps * 2000)
print(f"instructions per particle-step, first {steps} driven steps from the settled bed (callgrind): "
      f"LAMMPS {pl:.0f}, rheomap {pr:.0f}, ratio {pl / pr:.2f}")
PY
