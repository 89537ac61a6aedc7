#!/usr/bin/env python3
"""How few points of a full grid any refined map could run and still give every label, if the
phases are ordered (solid < bouncing bed < Leidenfrost < bidirectional Leidenfrost) and the order
never falls as A or f rises. Two numbers, from a full grid's sweep.csv:
- the certificate: the points that fix every other one under that order (the largest points of
  each lower set and the smallest of each upper set), plus the points the order cannot infer
  (undulations, failed): a lower bound for a map that knew the answer in advance;
- an order search: the first grid run, then, two at a time, the undecided point whose result
  decides the most others, until every point not run has one label from the order.
Both with the core-seconds of the points they run (the summaries' process_cpu_s).

python3 bench/refine_bound.py FULL_DIR [COARSE]
"""
import csv
import itertools
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_maps import core_s  # noqa: E402 (the points' core-seconds, as compare_maps counts them)

RANK = {"solid": 0, "bouncing_bed": 1, "undulations": 1, "leidenfrost": 2, "bidirectional_leidenfrost": 3}


def main():
    d = sys.argv[1]
    coarse = int(sys.argv[2]) if len(sys.argv) > 2 else 4
    rows = list(csv.DictReader(open(os.path.join(d, "sweep.csv"))))
    a = sorted({float(r["drive.amplitude_m"]) for r in rows})
    f = sorted({float(r["drive.frequency_hz"]) for r in rows})
    label, cost = {}, {}
    for r in rows:
        p = (a.index(float(r["drive.amplitude_m"])), f.index(float(r["drive.frequency_hz"])))
        label[p] = r["phase"] or "failed"
        cost[p] = core_s(d, r["point"])
    below = lambda p, q: p[0] <= q[0] and p[1] <= q[1]
    ordered = [p for p in label if label[p] in RANK]
    unordered = {p for p in label if label[p] not in ("solid", "bouncing_bed", "leidenfrost", "bidirectional_leidenfrost")}
    falls = [(p, q) for p in ordered for q in ordered if below(p, q) and RANK[label[p]] > RANK[label[q]]]

    cert = set(unordered)
    for k in range(3):
        low = [p for p in ordered if RANK[label[p]] <= k]
        high = [p for p in ordered if RANK[label[p]] > k]
        cert |= {p for p in low if not any(q != p and below(p, q) for q in low)}
        cert |= {p for p in high if not any(q != p and below(q, p) for q in high)}
    total = sum(cost.values())
    print(f"grid {len(a)} x {len(f)}: {len(unordered)} points outside the order "
          f"({', '.join(sorted({label[p] for p in unordered}))}), {len(falls)} pairs where the order falls")
    print(f"certificate: {len(cert)} points, {sum(cost[p] for p in cert):.0f} of {total:.0f} core-s")

    n_a, n_f = len(a), len(f)
    first = sorted({round(k * (n - 1) / (coarse - 1)) for k in range(coarse)} for n in (n_a,))[0]
    first_f = sorted({round(k * (n_f - 1) / (coarse - 1)) for k in range(coarse)})
    run = {(i, j) for i in first for j in first_f}

    def bounds(x):
        lo, hi = 0, 3
        for p in run:
            if label[p] not in RANK:
                continue
            if below(p, x):
                lo = max(lo, RANK[label[p]])
            if below(x, p):
                hi = min(hi, RANK[label[p]])
        return lo, hi

    while True:
        open_points = [x for x in itertools.product(range(n_a), range(n_f)) if x not in run and len(set(bounds(x))) > 1]
        if not open_points:
            break
        reach = lambda x: sum(1 for y in open_points if below(x, y) or below(y, x))
        open_points.sort(key=lambda x: -reach(x))
        run |= set(open_points[:2])
    wrong = []
    for x in itertools.product(range(n_a), range(n_f)):
        if x not in run and (label[x] not in RANK or RANK[label[x]] != bounds(x)[0] or label[x] == "undulations"):
            wrong.append(f"A[{x[0]}] f[{x[1]}] {label[x]}")
    print(f"order search from a {coarse} x {coarse} grid: {len(run)} points, "
          f"{sum(cost[p] for p in run):.0f} core-s; labels missed: {len(wrong)} {wrong}")


if __name__ == "__main__":
    main()
