#!/usr/bin/env python3
"""The fastest impacts each point of a sweep saw against the design impact speed its time step and
automatic stiffness were chosen for (2 A omega + sqrt(2 g L_z)), from the points' summaries.

python3 bench/impact_speeds.py SWEEP_DIR
Prints a markdown table (point, A, f, Gamma, phase, design and measured speeds, their ratio, the
point's core-seconds) and the ratio's range by phase.
"""
import collections
import glob
import json
import os
import sys


def main():
    d = sys.argv[1]
    rows = []
    for f in sorted(glob.glob(os.path.join(d, "p*", "summary.json"))):
        j = json.load(open(f))
        if "max_impact_speed_m_s" not in j:
            continue
        m = j["max_impact_speed_m_s"]
        design = j["time_step"]["design_impact_speed_m_s"]
        seen = max(m["pair"], m["wall"])
        rows.append((os.path.basename(os.path.dirname(f)), 1e3 * j.get("amplitude_m", 0), j.get("frequency_hz", 0),
                     j.get("gamma", 0), j.get("phase", "failed") if j.get("status") == "ok" else "failed", design, seen,
                     j.get("process_cpu_s", j.get("wall_s", 0))))
    print("| point | A [mm] | f [Hz] | Gamma | phase | design impact [m/s] | fastest seen [m/s] | seen / design | core-s |")
    print("|---|---|---|---|---|---|---|---|---|")
    by_phase = collections.defaultdict(list)
    for p, a, f, g, ph, des, seen, cost in rows:
        print(f"| {p} | {a:g} | {f:g} | {g:.3g} | {ph} | {des:.3g} | {seen:.3g} | {seen / des:.2f} | {cost:.0f} |")
        by_phase[ph].append(seen / des)
    print()
    for ph, r in sorted(by_phase.items()):
        print(f"- {ph}: seen / design {min(r):.2f}-{max(r):.2f} over {len(r)} points")


if __name__ == "__main__":
    main()
