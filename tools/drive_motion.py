#!/usr/bin/env python3
"""How a drive leaves the bed moving (docs/limitations.md, "The bed rings"): the kinetic energy and
speeds of a run's particles_final.csv by distance from the first pile's axis, near the floor, and
originals against fragments, with the share of the energy that is bed-scale motion (the mean flow
of 3 cm cells) rather than discs rattling about their neighbours; and from series.csv, the pile's
stick-slip (drops of its total force between rows) and, where the run wrote it, kinetic_J.
(bench/bed_motion.py measures a bed file's stillness for putting discs to sleep.)

    python3 tools/drive_motion.py RUN_DIR [RUN_DIR ...]

Masses are the discs' true masses (material.density x material.thickness x pi r^2), as kinetic_J in
series.csv and preparation.csv; rotation is 1/2 I w^2 with I = m r^2 / 2.
"""
import csv
import math
import os
import re
import sys

DISTANCE_BANDS_M = [(0.0, 0.03), (0.03, 0.06), (0.06, 0.10), (0.10, 1e9)]
SLIP_N = 5000.0  # N/m: a drop of the total force between two rows counted as a slip
CELL_M = 0.03    # the cells whose mean flow counts as bed-scale motion
FLOOR_M = 0.10   # discs below this height are "near the floor"


def scenario_number(run_yaml, key, default):
    """the first `key: number` of run.yaml (the resolved scenario), else default"""
    match = re.search(r"^\s*-?\s*" + key + r":\s*([-0-9.e+]+)\s*$", run_yaml, re.M)
    return float(match.group(1)) if match else default


def discs_of(run_dir):
    run_yaml = open(f"{run_dir}/run.yaml").read()
    areal = scenario_number(run_yaml, "density", 2500.0) * scenario_number(run_yaml, "thickness", 1.0)
    axis = scenario_number(run_yaml, "x", 0.0)   # the first pile's x (piles are the only list with x)
    discs = []
    with open(f"{run_dir}/particles_final.csv") as f:
        for row in csv.DictReader(f):
            r, vx, vy, w = (float(row[k]) for k in ("radius_m", "vx_m_s", "vy_m_s", "omega_rad_s"))
            m = areal * math.pi * r * r
            discs.append({"x": float(row["x_m"]), "y": float(row["y_m"]), "m": m, "vx": vx, "vy": vy,
                          "speed": math.hypot(vx, vy), "fragment": int(row["generation"]) > 0,
                          "free": int(row["coordination"]) == 0,
                          "energy": 0.5 * m * (vx * vx + vy * vy) + 0.25 * m * r * r * w * w})
    return discs, axis


def percentile(values, q):
    s = sorted(values)
    return s[min(len(s) - 1, int(q * (len(s) - 1) + 0.5))] if s else float("nan")


def mean_flow_share(discs):
    """the kinetic energy of each cell's mass-weighted mean velocity over the discs' translational energy"""
    cells = {}
    for d in discs:
        c = cells.setdefault((int(d["x"] / CELL_M), int(d["y"] / CELL_M)), [0.0, 0.0, 0.0])
        c[0] += d["m"]
        c[1] += d["m"] * d["vx"]
        c[2] += d["m"] * d["vy"]
    flow = sum(0.5 * (px * px + py * py) / m for m, px, py in cells.values() if m > 0)
    translation = sum(0.5 * d["m"] * d["speed"] ** 2 for d in discs)
    return flow / translation if translation > 0 else float("nan")


def series_report(run_dir):
    """the first pile's slips and, where series.csv has it, its kinetic_J before the first crush and at the end"""
    with open(f"{run_dir}/series.csv") as f:
        rows = list(csv.DictReader(f))
    first = [r for r in rows if r["pile"] == rows[0]["pile"]] if rows else []
    totals = [float(r["total_N"]) for r in first]
    slips = sum(1 for a, b in zip(totals, totals[1:]) if a - b > SLIP_N)
    line = f"  pile {first[0]['pile'] if first else '-'}: {len(first)} rows, {slips} drops of over {SLIP_N / 1000:.0f} kN/m between rows"
    if first and "kinetic_J" in first[0]:
        energy = [float(r["kinetic_J"]) for r in first]
        before = [e for r, e in zip(first, energy) if int(r["crushed"]) == 0]
        line += f"; kinetic_J median {percentile(energy, 0.5):.2g} J/m" + \
                (f", before the first crush up to {max(before):.3g}" if before else "") + \
                f", at most {max(energy):.3g}, at the end {energy[-1]:.3g} J/m"
    print(line)


def report(run_dir):
    if not os.path.exists(f"{run_dir}/particles_final.csv"):   # a study's copy keeps series.csv only
        print(f"{run_dir}: no particles_final.csv")
        series_report(run_dir)
        return
    discs, axis = discs_of(run_dir)
    total = sum(d["energy"] for d in discs)
    if total <= 0:
        print(f"{run_dir}: {len(discs)} discs, at rest")
        return
    print(f"{run_dir}: {len(discs)} discs, kinetic energy {total:.3g} J/m, median speed "
          f"{100 * percentile([d['speed'] for d in discs], 0.5):.2g} cm/s; mean flow of {100 * CELL_M:.0f} cm cells: "
          f"{100 * mean_flow_share(discs):.0f} % of the translational energy")
    print("| discs | n | energy share | median cm/s | p90 cm/s | rms cm/s | no loaded contact |")
    print("|---|---|---|---|---|---|---|")
    groups = [("originals", lambda d: not d["fragment"]), ("fragments", lambda d: d["fragment"])]
    for lo, hi in DISTANCE_BANDS_M:
        label = f"{100 * lo:.0f}-{100 * hi:.0f} cm from the axis" if hi < 1 else f"over {100 * lo:.0f} cm from the axis"
        groups.append((label, lambda d, lo=lo, hi=hi: lo <= abs(d["x"] - axis) < hi))
    groups.append((f"over 6 cm from the axis, below {100 * FLOOR_M:.0f} cm",
                   lambda d: abs(d["x"] - axis) >= 0.06 and d["y"] < FLOOR_M))
    for label, keep in groups:
        part = [d for d in discs if keep(d)]
        if not part:
            continue
        speeds = [d["speed"] for d in part]
        rms = math.sqrt(sum(s * s for s in speeds) / len(speeds))
        print(f"| {label} | {len(part)} | {100 * sum(d['energy'] for d in part) / total:.0f} % | "
              f"{100 * percentile(speeds, 0.5):.2g} | {100 * percentile(speeds, 0.9):.2g} | {100 * rms:.2g} | "
              f"{100 * sum(d['free'] for d in part) / len(part):.0f} % |")
    series_report(run_dir)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for run in sys.argv[1:]:
        report(run.rstrip("/"))
