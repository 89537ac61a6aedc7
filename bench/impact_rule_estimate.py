#!/usr/bin/env python3
"""What a time step following the impacts measured would save on a finished sweep, estimated.

python3 bench/impact_rule_estimate.py SWEEP_DIR [MARGIN ...]   (default margins 1.25 1.5 2)

At a fixed overlap target the automatic stiffness goes as v^2 and the step as 1/v (Hertz's contact
time, and the Rayleigh time as stiffness^-1/2; docs/design/time-step.md), so a point's cost scales with its design impact speed v. Each point's
design speed (time_step.design_impact_speed_m_s) is replaced by MARGIN x the fastest impact its
run saw (max_impact_speed_m_s, walls or pairs; at least 0.05 m/s, never above the design speed),
its core-s scaled by the ratio. An estimate: the runs at the softer setting would differ, and an
overlap stop would run a point again stiffer (sim/stiffness_raise.hpp). It assumes the automatic
stiffness set the step (not numerics.dt_s) and was below the real moduli (its cap) at the design
speed. Core-s: each point's process_cpu_s, or its wall_s where the summary predates that field.
"""
import collections
import glob
import json
import os
import sys


def main():
    sweep_dir = sys.argv[1]
    margins = [float(m) for m in sys.argv[2:]] or [1.25, 1.5, 2.0]
    total, by_f, est, est_by_f = 0.0, collections.defaultdict(float), collections.defaultdict(float), {}
    from_wall = 0
    for path in sorted(glob.glob(os.path.join(sweep_dir, "p*", "summary.json"))):
        s = json.load(open(path))
        if "process_cpu_s" not in s:
            from_wall += 1
        cost = s.get("process_cpu_s", s.get("wall_s", 0.0))
        design = s.get("time_step", {}).get("design_impact_speed_m_s")
        impacts = s.get("max_impact_speed_m_s", {})
        seen = max(impacts.get("wall", 0.0), impacts.get("pair", 0.0))
        f = s.get("frequency_hz", 0.0)
        total += cost
        by_f[f] += cost
        for m in margins:
            scale = min(1.0, max(m * seen, 0.05) / design) if design else 1.0
            est[m] += cost * scale
            est_by_f.setdefault(m, collections.defaultdict(float))[f] += cost * scale
    if total <= 0:
        sys.exit(f"{sweep_dir}: no finished point (pNNN/summary.json) to estimate from")
    print(f"{sweep_dir}: {total:.0f} core-s as run ({from_wall} points from their wall time)")
    for m in margins:
        print(f"  design speed {m} x the fastest impact seen: {est[m]:.0f} core-s ({100 * (1 - est[m] / total):.0f} % less)")
    print("| f [Hz] | core-s as run | " + " | ".join(f"x{m}" for m in margins) + " |")
    print("|---|---|" + "---|" * len(margins))
    for f in sorted(by_f):
        print(f"| {f:g} | {by_f[f]:.0f} | " + " | ".join(f"{est_by_f[m][f]:.0f}" for m in margins) + " |")


if __name__ == "__main__":
    main()
