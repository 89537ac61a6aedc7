#!/usr/bin/env python3
# The decided accuracy rule (maps/analysis/accuracy.cpp judge_settings) applied to an accuracy.csv
# written before the rule existed (no verdict column), with a bed-to-bed spread measured elsewhere:
#   python3 bench/rejudge_accuracy.py gallery/accuracy/paper_a5f150/accuracy.csv 0.018
import csv, sys, math
# The rule: |psi - psi_ref| <= max(tol |psi_ref|, floor);
# resolved where the bed-to-bed spread (standard deviation of psi, given relative to psi_ref) is within it.
path, rel_spread = sys.argv[1], float(sys.argv[2])
tol, floor = 0.03, 0.005
rows = list(csv.DictReader(open(path)))
ref = [r for r in rows if float(r['psi_error']) == 0][0]
pr = float(ref['psi']); t = max(tol * abs(pr), floor); sd = rel_spread * abs(pr)
print(f"psi_ref {pr:.5f} tolerance {t:.4f} spread {sd:.4f} -> {'resolved' if sd <= t else 'unresolved'}")
for r in rows:
    if r.get('role') == 'twin': continue
    d = abs(float(r['psi']) - pr)
    v = 'unresolved' if sd > t else ('within' if d <= t and r['phase_changed'] == 'no' and float(r['height_error']) <= tol and float(r['profile_error']) <= tol else 'outside')
    print(f"{r['stiffness_scale']:>10} x{r['step_scale']:<4} |dpsi| {d:.4f} {v} ({r['phase']}, {float(r['wall_s']):.0f} s)")
