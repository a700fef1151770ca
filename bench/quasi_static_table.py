#!/usr/bin/env python3
"""The tables of docs/pile-speed.md from bench/quasi_static.sh's rows.

First, across beds: per method and damping setting, one row per speed with the mean total
resistance over the beds that have it, its bed-to-bed standard error (the sample standard
deviation / sqrt(n)), n, the mean crushes and the mean inertial number. Then, with --beds, the
per-bed rows: total resistance +- the standard error of its window's series rows, and crushes.
With --short, only a pivot of the means, one column per setting (the table of docs/scenario-guide.md).

    python3 bench/quasi_static_table.py [--beds | --short] [bench/results/quasi_static.csv]"""
import csv
import math
import sys
from collections import defaultdict

args = [a for a in sys.argv[1:] if not a.startswith("--")]
path = args[0] if args else "bench/results/quasi_static.csv"
rows = list(csv.DictReader(open(path)))
SETTINGS = {"local0.7": "soft, local damping 0.7 (PFC's, the paper's)", "local0.3": "soft, local damping 0.3",
            "dashpot": "soft, dashpot 0.2, no local damping (the default)", "box2d": "box2d (rigid contacts)"}


def mean_se(xs):
    m = sum(xs) / len(xs)
    if len(xs) < 2:
        return m, float("nan")
    return m, math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1) / len(xs))


def across_beds(rows):
    """{(method, damping): {speed: [rows]}}, the first row of a (bed, method, damping, speed) kept"""
    seen, groups = set(), defaultdict(lambda: defaultdict(list))
    for r in rows:
        key = (r["bed"], r["method"], r["damping"], float(r["speed_m_s"]))
        if key in seen:
            continue
        seen.add(key)
        groups[(r["method"], r["damping"])][float(r["speed_m_s"])].append(r)
    return groups


def kn(x):
    return f"{x / 1e3:.2g}" if abs(x) < 1e4 else f"{x / 1e3:.3g}"


if "--short" in sys.argv[1:]:
    groups = across_beds(rows)
    settings = [k for k in (("soft", "local0.7"), ("soft", "local0.3"), ("soft", "dashpot"), ("box2d", "box2d")) if k in groups]
    names = {"local0.7": "soft, local damping 0.7", "local0.3": "soft, local 0.3", "dashpot": "soft, dashpot (default)",
             "box2d": "box2d"}
    print("| speed (m/s) | " + " | ".join(names[d] for _, d in settings) + " |")
    print("|---" * (1 + len(settings)) + "|")
    for v in sorted({v for k in settings for v in groups[k]}, reverse=True):
        cells = []
        for k in settings:
            rs = groups[k].get(v)
            cells.append(f"{kn(mean_se([float(r['total_N']) for r in rs])[0])} ({len(rs)})" if rs else "")
        print(f"| {v:g} | " + " | ".join(cells) + " |")
    sys.exit(0)

w = rows[0]
print(f"Mean total resistance over {float(w['depth_m']) - float(w['window_m']):g}-{float(w['depth_m']):g} m "
      "(kN/m), mean over the beds +- its bed-to-bed standard error (n beds):\n")
print("| setting | speed (m/s) | total (kN/m) | n | crushes | I |")
print("|---|---|---|---|---|---|")
for (method, damping), by_speed in across_beds(rows).items():
    for v in sorted(by_speed, reverse=True):
        rs = by_speed[v]
        m, se = mean_se([float(r["total_N"]) for r in rs])
        spread = "" if math.isnan(se) else f" +- {kn(se)}"
        crushes = sum(int(r["crushed"]) for r in rs) / len(rs)
        inertial = sum(float(r["inertial_number"]) for r in rs) / len(rs)
        print(f"| {SETTINGS.get(damping, damping)} | {v:g} | {kn(m)}{spread} | {len(rs)} | {crushes:.0f} | {inertial:.2g} |")

if "--beds" in sys.argv[1:]:
    print("\nPer bed: total resistance (kN/m) +- the standard error of the window's series rows, crushes:\n")
    print("| bed | setting | speed (m/s) | total (kN/m) | crushes | wall (s) |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['bed']} | {r['damping']} | {float(r['speed_m_s']):g} | {kn(float(r['total_N']))} +- "
              f"{kn(float(r['total_se_N']))} | {r['crushed']} | {float(r['wall_s']):.0f} |")
