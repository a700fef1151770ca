#!/usr/bin/env python3
"""docs/pile-speed.svg from bench/quasi_static.sh's rows: the total resistance, the crushes and the
inertial number of the flat paper pile against its speed, one line per method and damping setting,
each point the mean over the beds with a bar of +- its bed-to-bed standard error. Plain SVG text,
no plotting package.

    python3 bench/quasi_static_chart.py [bench/results/quasi_static.csv] [docs/pile-speed.svg]"""
import csv
import math
import sys
from collections import defaultdict

src = sys.argv[1] if len(sys.argv) > 1 else "bench/results/quasi_static.csv"
dst = sys.argv[2] if len(sys.argv) > 2 else "docs/pile-speed.svg"
rows = list(csv.DictReader(open(src)))

COLOURS = {"local0.7": "#c0392b", "local0.3": "#e67e22", "dashpot": "#2471a3", "box2d": "#1e8449"}
LABELS = {"local0.7": "soft, local damping 0.7 (the paper's)", "local0.3": "soft, local damping 0.3",
          "dashpot": "soft, dashpot 0.2 (the default)", "box2d": "box2d"}

# (setting) -> speed -> per-bed values of each figure; the first row of a bed, setting and speed counts
series, seen = defaultdict(lambda: defaultdict(lambda: defaultdict(list))), set()
for r in rows:
    key = (r["bed"], r["damping"], r["speed_m_s"])
    if key in seen:
        continue
    seen.add(key)
    v = float(r["speed_m_s"])
    series[r["damping"]][v]["total kN/m"].append(float(r["total_N"]) / 1e3)
    series[r["damping"]][v]["crushes"].append(float(r["crushed"]))
    series[r["damping"]][v]["inertial number"].append(float(r["inertial_number"]))


def stats(xs):
    m = sum(xs) / len(xs)
    se = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1) / len(xs)) if len(xs) > 1 else 0.0
    return m, se


W, H, PAD = 330, 260, 52   # one panel, px
panels = [("total kN/m", "total resistance (kN/m)", 0.01, 100), ("crushes", "crushes by 3 cm", 0.5, 500),
          ("inertial number", "inertial number I", 1e-4, 1)]
out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{3 * W}" height="{H + 70}" font-family="sans-serif" font-size="11">',
       f'<rect width="{3 * W}" height="{H + 70}" fill="white"/>']
vmin, vmax = 0.005, 10   # m/s, the x axis of every panel


def x_of(v, k):
    return k * W + PAD + (math.log10(v) - math.log10(vmin)) / (math.log10(vmax) - math.log10(vmin)) * (W - PAD - 12)


for k, (fig, title, lo, hi) in enumerate(panels):
    def y_of(y):
        y = min(max(y, lo), hi)
        return 12 + (math.log10(hi) - math.log10(y)) / (math.log10(hi) - math.log10(lo)) * (H - 50)

    x0, x1, y0, y1 = x_of(vmin, k), x_of(vmax, k), y_of(lo), y_of(hi)
    out.append(f'<rect x="{x0:.1f}" y="{y1:.1f}" width="{x1 - x0:.1f}" height="{y0 - y1:.1f}" fill="none" stroke="#444"/>')
    for e in range(round(math.log10(lo)), round(math.log10(hi)) + 1):
        y = y_of(10 ** e)
        out.append(f'<line x1="{x0:.1f}" x2="{x1:.1f}" y1="{y:.1f}" y2="{y:.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{x0 - 4:.1f}" y="{y + 4:.1f}" text-anchor="end">{10.0 ** e:g}</text>')
    for v in (0.01, 0.1, 1, 10):
        x = x_of(v, k)
        out.append(f'<line x1="{x:.1f}" x2="{x:.1f}" y1="{y1:.1f}" y2="{y0:.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{x:.1f}" y="{y0 + 14:.1f}" text-anchor="middle">{v:g}</text>')
    out.append(f'<text x="{(x0 + x1) / 2:.1f}" y="{y0 + 28:.1f}" text-anchor="middle">pile speed (m/s)</text>')
    out.append(f'<text transform="translate({k * W + 12},{(y0 + y1) / 2:.1f}) rotate(-90)" text-anchor="middle">{title}</text>')
    if fig == "inertial number":   # the quasi-static limit
        out.append(f'<line x1="{x0:.1f}" x2="{x1:.1f}" y1="{y_of(1e-3):.1f}" y2="{y_of(1e-3):.1f}" stroke="#888" stroke-dasharray="4 3"/>')
    if fig == "total kN/m":        # where the paper's 1e-6 m a step at 2e-6 s lies
        x = x_of(0.5, k)
        out.append(f'<line x1="{x:.1f}" x2="{x:.1f}" y1="{y1:.1f}" y2="{y0:.1f}" stroke="#888" stroke-dasharray="2 3"/>')
        out.append(f'<text x="{x + 3:.1f}" y="{y0 - 5:.1f}" fill="#555">paper</text>')
    for setting, by_speed in series.items():
        colour = COLOURS.get(setting, "#000")
        points = []
        for v in sorted(by_speed):
            m, se = stats(by_speed[v][fig])
            if m <= 0:
                continue
            x = x_of(v, k)
            points.append(f"{x:.1f},{y_of(m):.1f}")
            if se > 0:
                out.append(f'<line x1="{x:.1f}" x2="{x:.1f}" y1="{y_of(m - se):.1f}" y2="{y_of(m + se):.1f}" stroke="{colour}"/>')
            out.append(f'<circle cx="{x:.1f}" cy="{y_of(m):.1f}" r="2.5" fill="{colour}"/>')
        out.append(f'<polyline points="{" ".join(points)}" fill="none" stroke="{colour}" stroke-width="1.5"/>')
for i, setting in enumerate(series):
    x, y = 20 + i * 245, H + 55
    out.append(f'<line x1="{x}" x2="{x + 18}" y1="{y - 4}" y2="{y - 4}" stroke="{COLOURS.get(setting, "#000")}" stroke-width="2"/>')
    out.append(f'<text x="{x + 22}" y="{y}">{LABELS.get(setting, setting)}</text>')
out.append("</svg>")
open(dst, "w").write("\n".join(out) + "\n")
print(f"wrote {dst}")
