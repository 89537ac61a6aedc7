#!/usr/bin/env python3
"""The order parameters that decided the labels of chosen points of a sweep, as a markdown table.

python3 bench/phase_points.py runs/paper_map_rc/sweep.csv [A_mm/f_Hz ...]
(no points: every point). Reads sweep.csv as `rheomap sweep` / `rheomap map` write it.
python3 bench/phase_points.py SWEEP.csv --ranges: each order parameter's range over the points of
each phase (bouncing beds that strike the lid apart), the measured margins docs/phases.md quotes.
"""
import csv
import sys

COLUMNS = [("phase", "phase"), ("lid_contact", "lid"), ("psi_reported", "psi"), ("stop_reason", "stop"),
           ("motion_period_cycles", "P"), ("flight_fraction", "flight"), ("phi_max", "phi max"),
           ("phi_floor", "phi floor"), ("phi_lid", "phi lid"), ("z_at_max_over_d", "z max [d]"),
           ("collective_motion", "CM / fluct."), ("lid_impulse", "lid J / MAw"),
           ("lid_power_share", "lid work share"), ("lid_temperature_ratio", "T lid / T peak"),
           ("convection", "rolls"), ("convection_noise", "noise"), ("convection_persistence", "halves corr."),
           ("undulation_over_d", "waves [d]"), ("column_wave", "column wave")]


def number(text):
    try:
        v = float(text)
    except ValueError:
        return text
    return f"{v:.3g}"


def ranges(rows):
    groups = {}
    for r in rows:
        if not r.get("phase"):
            continue
        name = r["phase"] + (" (lid_contact)" if r.get("lid_contact") in ("1", "true", "yes") else "")
        groups.setdefault(name, []).append(r)
    print("| phase | points | " + " | ".join(h for c, h in COLUMNS[4:]) + " |")
    print("|---" * (len(COLUMNS) - 2) + "|")
    for name in sorted(groups):
        cells = [name, str(len(groups[name]))]
        for c, _ in COLUMNS[4:]:
            values = [float(r[c]) for r in groups[name] if r.get(c) not in (None, "")]
            cells.append(f"{number(str(min(values)))}-{number(str(max(values)))}" if values else "-")
        print("| " + " | ".join(cells) + " |")


def main():
    rows = list(csv.DictReader(open(sys.argv[1])))
    if rows and "motion_period_cycles" not in rows[0]:  # written before the motion's period had its own column
        print(f"{sys.argv[1]}: an older sweep.csv (its last period_cycles is the motion's); `rheomap map` rewrites it",
              file=sys.stderr)
        for r in rows:
            r["motion_period_cycles"] = r["period_cycles"]  # DictReader keeps the last of a repeated name
    if sys.argv[2:] == ["--ranges"]:
        ranges(rows)
        return
    wanted = [tuple(float(x) for x in p.split("/")) for p in sys.argv[2:]]
    # The sweep's other axes (a wall friction, a fill), each a column before A: the columns between
    # the point's name and gamma.
    names = list(rows[0].keys()) if rows else []
    axes = [k for k in names[1:names.index("gamma")] if k not in ("drive.amplitude_m", "drive.frequency_hz")] if rows else []
    print("| " + "".join(f"{k} | " for k in axes) + "A [mm] | f [Hz] | S | " + " | ".join(h for _, h in COLUMNS) + " |")
    print("|---" * (len(axes) + len(COLUMNS) + 3) + "|")
    for r in rows:
        f_hz = float(r["drive.frequency_hz"])
        # An amplitude set for the whole sweep is no axis: from Gamma = A omega^2 / g.
        a_mm = 1000 * (float(r["drive.amplitude_m"]) if "drive.amplitude_m" in r
                       else float(r["gamma"]) * 9.81 / (2 * 3.141592653589793 * f_hz) ** 2)
        if wanted and not any(abs(a_mm - a) < 1e-6 and abs(f_hz - f) < 1e-6 for a, f in wanted):
            continue
        cells = [number(r[k]) for k in axes] + [f"{a_mm:.3g}", f"{f_hz:g}", number(r["shaking_strength"])]
        cells += [number(r[c]) if r[c] else "-" for c, _ in COLUMNS]
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
