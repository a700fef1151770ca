#!/usr/bin/env python3
"""bench/quasi_static_deep.sh's rows and table.

    python3 bench/quasi_static_deep.py row RUN_FOLDER BED_NAME     # one results.csv row from a run
    python3 bench/quasi_static_deep.py table [RESULTS_CSV]         # per bed, then mean +- bed-to-bed se

The table's default is bench/results/quasi_static_45cm.csv."""
import csv
import math
import sys


def summary(folder):
    s = {}
    for line in open(folder + "/summary.yaml"):
        k, _, v = line.strip().lstrip("- ").partition(": ")
        if k not in s:
            s[k] = v
    return s


if sys.argv[1] == "row":
    s = summary(sys.argv[2])
    print(f"{sys.argv[3]},{s['depth_m']},{float(s['final_tip_N']):.6g},{float(s['final_total_N']):.6g},{s['crushed']},"
          f"{s['max_generation']},{s['particles_end']},{s['deep_overlaps_max']},{float(s['inertial_number']):.3g},"
          f"{s['steps']},{float(s['wall_s']):.0f}")
    sys.exit(0)

rows = list(csv.DictReader(open(sys.argv[2] if len(sys.argv) > 2 else "bench/results/quasi_static_45cm.csv")))
print("| bed | tip (kN/m) | total (kN/m) | crushes | generation | particles | I | wall (min) |")
print("|---|---|---|---|---|---|---|---|")
for r in rows:
    print(f"| {r['bed']} | {float(r['final_tip_N']) / 1e3:.3g} | {float(r['final_total_N']) / 1e3:.3g} | {r['crushed']} | "
          f"{r['max_generation']} | {r['particles_end']} | {float(r['inertial_number']):.2g} | {float(r['wall_s']) / 60:.0f} |")


def mean_se(key):
    xs = [float(r[key]) for r in rows]
    m = sum(xs) / len(xs)
    se = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1) / len(xs)) if len(xs) > 1 else float("nan")
    return m, se


tip, total, crushes = mean_se("final_tip_N"), mean_se("final_total_N"), mean_se("crushed")
print(f"| mean of {len(rows)} +- se | {tip[0] / 1e3:.3g} +- {tip[1] / 1e3:.2g} | {total[0] / 1e3:.3g} +- {total[1] / 1e3:.2g} | "
      f"{crushes[0]:.0f} +- {crushes[1]:.0f} | | | | |")
