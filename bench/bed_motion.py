#!/usr/bin/python3
"""bench/bed_motion.py BED [PILE_X]: how still a bed's discs are, the measure behind putting discs to
sleep (docs/multirate.md). Reads a crushbox bed file (docs/beds-and-resume.md: the `discs` section,
columns id x_m y_m radius_m generation vx_m_s vy_m_s omega_rad_s) and prints, by distance from the
pile axis x = PILE_X (m, default 0.2) and by radius, the count of discs and the median and 90th
percentile of their speed |v| + |omega| r (m/s)."""
import math
import sys


def discs(path):
    lines = open(path).read().split("\n")
    for k, line in enumerate(lines):
        if line.startswith("columns id"):
            count = int(lines[k - 1].split()[1])
            names = line.split()[1:]
            for row in lines[k + 1:k + 1 + count]:
                yield dict(zip(names, map(float, row.split())))
            return
    sys.exit(f"{path}: no discs section")


def quantile(values, f):
    return values[int(f * (len(values) - 1))]


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    axis = float(sys.argv[2]) if len(sys.argv) == 3 else 0.2
    groups = {}
    for d in discs(sys.argv[1]):
        speed = math.hypot(d["vx_m_s"], d["vy_m_s"]) + abs(d["omega_rad_s"]) * d["radius_m"]
        band = min(int(abs(d["x_m"] - axis) / 0.05), 3)   # 0-5, 5-10, 10-15, 15+ cm from the axis
        size = "3 mm discs" if d["generation"] == 0 else "fragments"
        groups.setdefault((band, size), []).append(speed)
    print("| from the pile axis | discs | count | median speed (m/s) | 90th percentile (m/s) |")
    print("|---|---|---|---|---|")
    for (band, size), speeds in sorted(groups.items()):
        speeds.sort()
        where = f"{5 * band}-{5 * band + 5} cm" if band < 3 else "15 cm and more"
        print(f"| {where} | {size} | {len(speeds)} | {quantile(speeds, 0.5):.3g} | {quantile(speeds, 0.9):.3g} |")


main()
