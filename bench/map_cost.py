#!/usr/bin/env python3
"""A sweep's cost from its points' own summaries: core-seconds (each point's process_cpu_s, its CPU
time; for summaries written before that field, its wall_s, honest only with one point per core), by
frequency column, with the replicas' beds, against a baseline sweep.csv's wall_s.

python3 bench/map_cost.py SWEEP_DIR [BASELINE_SWEEP.csv]
e.g. python3 bench/map_cost.py gallery/sweeps/paper bench/paper_map_fixed40.csv
Also lists each point's cycles, stop reason and psi, and the points with replicas and their states.
"""
import collections
import csv
import glob
import json
import os
import sys


def summary(path):
    try:
        return json.load(open(path))
    except (OSError, ValueError):
        return None


def core_s(s):
    return s.get("process_cpu_s", s["wall_s"])


def main():
    sweep_dir = sys.argv[1]
    sweep = json.load(open(os.path.join(sweep_dir, "sweep.json")))
    keys = [a["key"] for a in sweep["axes"]]
    by_f, beds_by_f, done = collections.defaultdict(float), collections.Counter(), set()
    rows = []
    by_cpu = all_beds = 0
    for p in sweep["points"]:
        v = dict(zip(keys, p["values"]))
        f = v.get("drive.frequency_hz")
        d = os.path.join(sweep_dir, p["folder"])
        s = summary(os.path.join(d, "summary.json"))
        if not s or "phase" not in s or os.path.exists(os.path.join(d, "checkpoint.bin")):
            continue
        done.add(p["folder"])
        beds = [s] + [r for r in (summary(x) for x in sorted(glob.glob(os.path.join(d, "replica_*", "summary.json")))) if r]
        by_f[f] += sum(core_s(b) for b in beds)
        by_cpu += sum("process_cpu_s" in b for b in beds)
        all_beds += len(beds)
        beds_by_f[f] += len(beds)
        pool = summary(os.path.join(d, "replicas.json"))
        rows.append((p["folder"], 1000 * v.get("drive.amplitude_m", 0), f, s["phase"], s["psi"].get("reported"),
                     s["run_control"]["cycles_run"], s["run_control"]["stop_reason"], len(beds),
                     pool.get("states", "") if pool else "", sum(core_s(b) for b in beds)))
    base = collections.defaultdict(float)
    base_done = collections.defaultdict(float)
    if len(sys.argv) > 2:
        for r in csv.DictReader(open(sys.argv[2])):
            base[float(r["drive.frequency_hz"])] += float(r["wall_s"])
            if r["point"] in done:
                base_done[float(r["drive.frequency_hz"])] += float(r["wall_s"])
    print(f"{len(done)} of {len(sweep['points'])} points done; core-s of {by_cpu} of {all_beds} beds from their CPU time, "
          "the rest from their wall time\n")
    print("| point | A [mm] | f [Hz] | phase | psi | cycles | stop | beds | states | core-s |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print("| " + " | ".join(str(x) if not isinstance(x, float) else f"{x:g}" for x in r[:-1]) + f" | {r[-1]:.0f} |")
    print("\n| f [Hz] | beds run | core-s | baseline core-s, same points | baseline core-s, column |")
    print("|---|---|---|---|---|")
    for f in sorted(set(by_f) | set(base)):
        print(f"| {f:g} | {beds_by_f[f]} | {by_f[f]:.0f} | {base_done[f]:.0f} | {base[f]:.0f} |")
    print(f"| all | {sum(beds_by_f.values())} | {sum(by_f.values()):.0f} | {sum(base_done.values()):.0f} | "
          f"{sum(base.values()):.0f} |")


if __name__ == "__main__":
    main()
