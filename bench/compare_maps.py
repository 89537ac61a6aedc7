#!/usr/bin/env python3
"""A refined map against the full grid of the same plane, from their sweep.csv files: the points
each ran and their core-seconds, the phase label of every grid point (the differing ones listed,
with whether the full grid's point is multistable there or the refined one inferred it), and psi
where the refined map inferred it, against its tolerance.

python3 bench/compare_maps.py FULL_DIR REFINED_DIR [PSI_TOLERANCE [PSI_FLOOR]]
"""
import csv
import json
import os
import sys


def rows(d):
    return {r["point"]: r for r in csv.DictReader(open(os.path.join(d, "sweep.csv")))}


def core_s(d, point):
    """The point's CPU seconds where its summary has them, else its wall seconds (and its replicas')."""
    total = 0.0
    for root, _, files in os.walk(os.path.join(d, point)):
        if "summary.json" in files:
            s = json.load(open(os.path.join(root, "summary.json")))
            total += s.get("process_cpu_s", s.get("wall_s", 0.0))
    return total


def main():
    full_dir, refined_dir = sys.argv[1], sys.argv[2]
    tol = float(sys.argv[3]) if len(sys.argv) > 3 else 0.1
    floor = float(sys.argv[4]) if len(sys.argv) > 4 else 0.005
    full, refined = rows(full_dir), rows(refined_dir)
    run = [p for p, r in refined.items() if r["status"] in ("ok", "failed")]
    inferred = [p for p, r in refined.items() if r["status"] == "inferred"]
    missing = [p for p, r in refined.items() if r["status"] == "missing"]
    full_run = [p for p, r in full.items() if r["status"] in ("ok", "failed")]
    print(f"grid points: {len(full)}; the full grid ran {len(full_run)}, the refined map {len(run)} "
          f"({100 * len(run) / max(1, len(full)):.0f} %), inferred {len(inferred)}, left {len(missing)}")
    cf = sum(core_s(full_dir, p) for p in full_run)
    cr = sum(core_s(refined_dir, p) for p in run)
    print(f"core-seconds: full {cf:.0f}, refined {cr:.0f} ({100 * cr / max(cf, 1e-9):.0f} %)")
    differ = []
    for p in sorted(full):
        a, b = full[p]["phase"], refined.get(p, {}).get("phase", "")
        if a != b:
            why = []
            if full[p].get("multistable") == "yes" or full[p].get("two_levels") == "yes":
                why.append("multistable in the full grid")
            why.append(refined[p]["status"])
            differ.append((p, a, b, ", ".join(why)))
    print(f"labels: {len(full) - len(differ)} of {len(full)} the same")
    for p, a, b, why in differ:
        print(f"  {p}: full {a or '-'}, refined {b or '-'} ({why})")
    worst, outside = 0.0, []
    for p in inferred:
        if not full[p]["specific_damping_capacity"] or not refined[p]["specific_damping_capacity"]:
            continue
        ref, got = float(full[p]["specific_damping_capacity"]), float(refined[p]["specific_damping_capacity"])
        err = abs(got - ref)
        worst = max(worst, err / max(abs(ref), floor))
        if err > max(tol * abs(ref), floor):
            outside.append((p, ref, got))
    print(f"psi inferred at {len(inferred)} points: largest miss {100 * worst:.0f} % of psi; "
          f"{len(outside)} beyond max({tol:g} |psi|, {floor:g})")
    for p, ref, got in outside:
        print(f"  {p}: full {ref:.3g}, inferred {got:.3g}")


if __name__ == "__main__":
    main()
