#!/usr/bin/env python3
"""The tables of docs/pile-speed.md from bench/quasi_static.sh's rows: per bed and method, one row
per speed, a column pair (total resistance +- its standard error over the window's series rows,
crushes) per damping setting, and the inertial number of the first setting.

    python3 bench/quasi_static_table.py [bench/results/quasi_static.csv]"""
import csv
import sys
from collections import defaultdict

path = sys.argv[1] if len(sys.argv) > 1 else "bench/results/quasi_static.csv"
rows = list(csv.DictReader(open(path)))
groups = defaultdict(list)
for r in rows:
    groups[(r["bed"], r["method"])].append(r)
for (bed, method), rs in groups.items():
    dampings = list(dict.fromkeys(r["damping"] for r in rs))
    speeds = sorted({float(r["speed_m_s"]) for r in rs}, reverse=True)
    at = {(r["damping"], float(r["speed_m_s"])): r for r in rs}
    w = rs[0]
    print(f"\n{bed}, {method}, mean over {float(w['depth_m']) - float(w['window_m']):g}-{float(w['depth_m']):g} m:\n")
    head = "| speed (m/s) |" + "".join(f" {d}: total (kN/m) | crushes |" for d in dampings) + f" I ({dampings[0]}) |"
    print(head)
    print("|---" * (2 + 2 * len(dampings)) + "|")
    for v in speeds:
        cells = []
        for d in dampings:
            r = at.get((d, v))
            cells += [f"{float(r['total_N']) / 1e3:.3g} +- {float(r['total_se_N']) / 1e3:.2g}", r["crushed"]] if r else ["", ""]
        first = at.get((dampings[0], v))
        inertial = f"{float(first['inertial_number']):.2g}" if first else ""
        print(f"| {v:g} | " + " | ".join(cells) + f" | {inertial} |")
